#include "server/session/Replay.hpp"

#include <chrono>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "common/app/CliMain.hpp"
#include "common/scene/SceneError.hpp"
#include "server/dds/SessionPublisher.hpp"
#include "server/dds/WireConvert.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "server/session/RecordedRun.hpp"

namespace velos::server {

namespace {

using Clock = std::chrono::steady_clock;

/// The first field in which `got` differs from `want`, or empty.
std::string difference(const std::vector<AgentState>& want, const std::vector<AgentFrame>& got_chunks) {
  std::vector<AgentState> got;
  for (const auto& c : got_chunks) got.insert(got.end(), c.agents().begin(), c.agents().end());
  if (want.size() != got.size())
    return "the recording has " + std::to_string(want.size()) + " agents, the replay " + std::to_string(got.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const AgentState &w = want[i], &g = got[i];
    if (w == g) continue;
    std::ostringstream o;
    o.precision(9);
    o << "agent " << w.id() << ": recorded (" << w.x() << ", " << w.y() << ") v (" << w.vx() << ", " << w.vy()
      << ") status " << int(w.status()) << ", replayed (" << g.x() << ", " << g.y() << ") v (" << g.vx() << ", "
      << g.vy() << ") status " << int(g.status());
    return o.str();
  }
  return {};
}

}  // namespace

int replay_session(const std::filesystem::path& file, transport::Participant* participant, const ReplayOptions& o) {
  const SessionReader rec(file);
  const std::uint64_t publish_every = std::stoull(rec.meta("publish_every"));
  const auto host = host_of_recording(rec);
  const std::vector<RecordedInput> inputs = rec.inputs();
  const auto ticks = rec.frame_ticks();
  const std::set<std::pair<std::uint32_t, std::uint64_t>> recorded(ticks.begin(), ticks.end());
  if (!rec.damage().empty())
    std::fprintf(stderr, "velos-server: %s is damaged (%s): replaying its %zu inputs and %zu frames before the damage\n",
                 file.c_str(), rec.damage().c_str(), inputs.size(), recorded.size());
  if (!recorded.count({0u, 0ull}))
    throw scene::InputError(file.string(), 0, 0, "the recording has no frame at its start (run 0, tick 0)",
                            "a whole session recording written by velos-server --record");

  std::optional<SessionPublisher> pub;
  if (participant) {
    pub.emplace(*participant);
    pub->publish_session(host->session_info());
    if (o.wait_subscribers > 0 &&
        !transport::wait_until([&] { return pub->frame_readers() >= o.wait_subscribers; },
                               std::chrono::milliseconds(static_cast<long>(o.wait_timeout * 1000)))) {
      std::fprintf(stderr, "velos-server: no %d subscriber(s) joined within %.1f s\n", o.wait_subscribers, o.wait_timeout);
      return app::kExitFailure;
    }
  }

  std::vector<AgentFrame> chunks;
  std::size_t compared = 0;
  std::string differs;
  const auto wall0 = Clock::now();
  RecordedRunHooks hooks;
  hooks.at_tick = [&](const SessionHost& h) {
    const std::pair key{h.resets(), h.sim().tick()};
    const bool is_recorded = recorded.count(key) > 0;
    if (is_recorded) {
      to_wire(h.sim(), monotonic_ns(), chunks);
      differs = difference(rec.frame(key.first, key.second), chunks);
      if (!differs.empty()) {
        differs = "at run " + std::to_string(key.first) + " tick " + std::to_string(key.second) + ": " + differs;
        return false;
      }
      ++compared;
    }
    if (pub && (is_recorded || key.second % publish_every == 0)) pub->publish_frame(h.sim(), monotonic_ns());
    return true;
  };
  hooks.after_inputs = [&](SessionHost& h) {
    if (!pub) return;
    auto events = h.take_events();
    pub->publish_events(events);
    if (h.take_info_changed()) pub->publish_session(h.session_info());
  };
  hooks.after_step = [&](const SessionHost& h) {
    if (o.speed > 0.0)
      std::this_thread::sleep_until(wall0 + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(h.sim().time() / o.speed)));
  };
  const std::string problem = run_recorded_inputs(*host, inputs, hooks);
  if (!differs.empty()) {
    std::fprintf(stderr, "velos-server: the replay differs from %s %s\n", file.c_str(), differs.c_str());
    return app::kExitFailure;
  }
  if (!problem.empty() || compared != recorded.size()) {
    std::fprintf(stderr, "velos-server: %s: %s (%zu of %zu recorded frames compared)\n", file.c_str(),
                 problem.empty() ? "the replay ended early" : problem.c_str(), compared, recorded.size());
    return app::kExitFailure;
  }
  if (pub) {
    pub->flush_frames(std::chrono::seconds(2));
    SessionInfo last = host->session_info();
    last.status(SessionStatus::SESSION_FINISHED);
    pub->publish_session(last);
    pub->flush(std::chrono::seconds(2));
  }
  std::printf("replay of %s: %zu frames and %zu inputs, every frame identical to the recording\n", file.c_str(), compared,
              inputs.size());
  if (!rec.damage().empty()) {
    std::fprintf(stderr, "velos-server: %s: only what came before the damage was checked (%s)\n", file.c_str(), rec.damage().c_str());
    return app::kExitFailure;
  }
  return app::kExitOk;
}

}  // namespace velos::server
