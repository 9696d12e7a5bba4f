#include "server/session/LiveSession.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "common/app/CliMain.hpp"
#include "server/dds/SessionPublisher.hpp"
#include "server/dds/WireConvert.hpp"
#include "server/recorder/SessionRecording.hpp"

namespace velos::server {

using Clock = std::chrono::steady_clock;

std::uint64_t publish_interval(double rate, double dt) {
  return static_cast<std::uint64_t>(std::max(1.0, std::round(1.0 / (rate * dt))));
}

int run_live_session(SessionHost& host, transport::Participant& participant, const LiveOptions& o,
                     const std::atomic<bool>& stop) {
  SessionPublisher pub(participant);
  InputIntake intake(participant, o.intake);
  intake.restore_joined_from(o.joined_from);
  intake.restore_applied(o.applied);
  std::optional<SessionWriter> rec;
  if (o.record && o.resume) {
    rec.emplace(*o.record, SessionWriter::Append{});
  } else if (o.record) {
    rec.emplace(*o.record, o.meta);
    rec->set_meta("publish_every", std::to_string(o.publish_every));
    rec->set_meta("checkpoint_every", std::to_string(o.checkpoint_every));
  }
  // A recording that fails (a full disk) stops; the session goes on for everyone.
  auto recording = [&](const auto& write) {
    if (!rec) return;
    try {
      write();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "velos-server: recording stopped: %s\n", e.what());
      rec.reset();
    }
  };
  auto publish_info = [&] { pub.publish_session(host.session_info()); };
  auto flush_events = [&] {
    auto events = host.take_events();
    if (events.empty()) return;
    pub.publish_events(events);
    recording([&] { rec->events(events); });
  };
  // A frame is recorded with the state at its tick before that tick's inputs (the replay's rule).
  auto publish_frame = [&](bool record) {
    pub.publish_frame(host.sim(), monotonic_ns());
    if (record) recording([&] {
      rec->frame(host.resets(), pub.last_frame());
      rec->ship(host.resets(), pub.last_ship(), host.session_info());
    });
  };

  publish_info();
  if (o.wait_subscribers > 0) {
    std::fprintf(stderr, "velos-server: waiting for %d subscriber(s)\n", o.wait_subscribers);
    const bool joined = transport::wait_until(
        [&] {
          return stop || (pub.frame_readers() >= o.wait_subscribers && pub.session_subscribers() >= o.wait_subscribers &&
                          pub.ship_subscribers() >= o.wait_subscribers);
        },
        std::chrono::milliseconds(static_cast<long>(o.wait_timeout * 1000)));
    if (!joined) {
      std::fprintf(stderr, "velos-server: no %d subscriber(s) joined within %.1f s\n", o.wait_subscribers, o.wait_timeout);
      return app::kExitFailure;
    }
  }
  // A resumed session's frame at its checkpoint is recorded already (or its tick is not one to record).
  publish_frame(!o.resume);
  host.take_frame_request();

  std::vector<Input> inputs;
  std::vector<Rejection> rejected;
  std::uint64_t applied = 0;  // inputs taken in, recorded and applied (the soak checks the recording holds them)
  // The (run, tick) the last input was applied at: a frame recorded there would show it, and a
  // recorded frame must be the state before its tick's inputs.
  std::pair<std::uint32_t, std::uint64_t> applied_at{~0u, ~0ull};
  bool anchored = false;
  std::uint64_t generation = host.generation();
  Clock::time_point wall0;
  double sim0 = 0.0;
  auto last_info = Clock::now(), last_commit = Clock::now();
  while (!host.finished() && !stop) {
    const auto now = Clock::now();
    intake.poll(now, host.participants(), inputs, rejected);
    for (const auto& r : rejected) host.reject(r.participant, r.client, r.topic, r.why);
    for (const auto& in : inputs) {
      ++applied;
      recording([&] { rec->input(host.resets(), host.sim().tick(), in); });
      host.apply(in);
      applied_at = {host.resets(), host.sim().tick()};
    }
    for (std::uint32_t p : intake.timed_out(host.participants(), now)) {
      recording([&] { rec->timeout(host.resets(), host.sim().tick(), p); });
      host.time_out(p);
      applied_at = {host.resets(), host.sim().tick()};
    }
    if (host.generation() != generation) {  // a reset or a new speed: the clock starts again
      generation = host.generation();
      anchored = false;
    }
    if (host.take_frame_request()) publish_frame(false);  // a late joiner sees the crowd at once

    const double sim_before = host.sim().time();
    const bool stepped = host.step();
    if (stepped && (host.sim().tick() % o.publish_every == 0 || host.finished())) publish_frame(true);
    flush_events();
    if (host.take_info_changed() || now - last_info > std::chrono::seconds(1)) {
      publish_info();
      last_info = now;
    }
    if (rec && now - last_commit > std::chrono::duration<double>(o.checkpoint_every)) {
      recording([&] { rec->checkpoint({host.resets(), host.sim().tick()}, intake.joined_from()); });
      last_commit = now;
    }
    if (!stepped) {  // paused or waiting: idle on the inputs
      anchored = false;
      intake.wait(std::chrono::milliseconds(10));
    } else if (host.speed() > 0.0) {
      if (!anchored) {
        wall0 = now;
        sim0 = sim_before;
        anchored = true;
      }
      // In slices, so that a signal is heard however slow the session runs.
      const auto due = wall0 + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>((host.sim().time() - sim0) / host.speed()));
      while (!stop && Clock::now() < due)
        std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(20)));
    }
  }
  if (!host.finished()) {
    // Stopped by a signal: the last state is published, and recorded unless this tick's inputs
    // are already in it.
    const bool before_inputs = applied_at != std::pair{host.resets(), host.sim().tick()};
    publish_frame(before_inputs && host.sim().tick() % o.publish_every != 0);
  }
  std::vector<Rejection> untold;
  intake.flush_notices(untold);
  for (const auto& r : untold) host.reject(r.participant, r.client, r.topic, r.why);
  flush_events();
  // The recorders get the last frames before they hear that the session is over.
  pub.flush_frames(std::chrono::seconds(2));
  SessionInfo last = host.session_info();
  last.status(SessionStatus::SESSION_FINISHED);
  pub.publish_session(last);
  recording([&] {
    rec->checkpoint({host.resets(), host.sim().tick()}, intake.joined_from());
    rec->close();
  });
  if (!pub.flush(std::chrono::seconds(2)))
    std::fprintf(stderr, "velos-server: not every subscriber acknowledged the end of the session\n");
  const auto& st = pub.stats();
  std::fprintf(stderr, "velos-server: finished at tick %llu (t = %.2f s), %zu/%zu arrived, %llu frames published%s\n",
               static_cast<unsigned long long>(host.sim().tick()), host.sim().time(), host.sim().crowd().arrived_count(),
               host.sim().scene_agents(), static_cast<unsigned long long>(st.frames),
               st.failed_writes ? ", some writes failed (dropped)" : "");
  std::fprintf(stderr, "velos-server: %llu inputs applied%s\n", static_cast<unsigned long long>(applied),
               rec ? " and recorded" : "");
  if (st.reliable_skipped > 0)
    std::fprintf(stderr, "velos-server: %llu ticks were not sent to a recorder that had fallen behind\n",
                 static_cast<unsigned long long>(st.reliable_skipped));
  return app::kExitOk;
}

}  // namespace velos::server
