#include "server/session/Replay.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "common/app/CliMain.hpp"
#include "common/scene/SceneLoader.hpp"
#include "server/dds/SessionPublisher.hpp"
#include "server/dds/WireConvert.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "server/session/SessionHost.hpp"

namespace velos::server {

namespace {

using Clock = std::chrono::steady_clock;

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  const std::filesystem::path scene_file = rec.meta("scene_file");
  const std::string case_name = rec.meta("case");
  if (const auto it = rec.meta().find("scene_text"); it != rec.meta().end() && file_text(scene_file) != it->second)
    std::fprintf(stderr, "velos-server: warning: %s changed since the session was recorded; the replay may differ\n",
                 scene_file.c_str());
  HostOptions ho;
  ho.seed = std::stoull(rec.meta("seed"));
  ho.wait_start = rec.meta("wait_start") == "1";
  ho.avatar_speed = std::stod(rec.meta("avatar_speed"));
  const std::uint64_t publish_every = std::stoull(rec.meta("publish_every"));
  SessionHost host(scene::load_scene(scene_file, case_name), ho);

  const std::vector<RecordedInput> inputs = rec.inputs();
  const auto ticks = rec.frame_ticks();
  const std::set<std::pair<std::uint32_t, std::uint64_t>> recorded(ticks.begin(), ticks.end());

  std::optional<SessionPublisher> pub;
  if (participant) {
    pub.emplace(*participant);
    pub->publish_session(host.session_info());
    if (o.wait_subscribers > 0 &&
        !transport::wait_until([&] { return pub->frame_subscribers() >= o.wait_subscribers; },
                               std::chrono::milliseconds(static_cast<long>(o.wait_timeout * 1000)))) {
      std::fprintf(stderr, "velos-server: no %d subscriber(s) joined within %.1f s\n", o.wait_subscribers, o.wait_timeout);
      return app::kExitFailure;
    }
  }

  std::vector<AgentFrame> chunks;
  std::size_t next = 0, compared = 0;
  const auto wall0 = Clock::now();
  for (;;) {
    const std::pair key{host.resets(), host.sim().tick()};
    const bool publish = key.second % publish_every == 0 || host.finished();
    if (recorded.count(key) || (pub && publish)) {
      to_wire(host.sim(), monotonic_ns(), chunks);
      if (recorded.count(key)) {
        if (const std::string d = difference(rec.frame(key.first, key.second), chunks); !d.empty()) {
          std::fprintf(stderr, "velos-server: replay differs from %s at run %u tick %llu: %s\n", file.c_str(), key.first,
                       static_cast<unsigned long long>(key.second), d.c_str());
          return app::kExitFailure;
        }
        ++compared;
      }
      if (pub) pub->publish_frame(host.sim(), monotonic_ns());
    }
    while (next < inputs.size() && inputs[next].run == key.first && inputs[next].tick == key.second) {
      const RecordedInput& in = inputs[next++];
      if (in.input) host.apply(*in.input);
      else host.time_out(in.participant);
    }
    if (pub) {
      auto events = host.take_events();
      pub->publish_events(events);
      if (host.take_info_changed()) pub->publish_session(host.session_info());
    }
    if (host.finished()) break;
    if (!host.wants_step()) {
      if (next < inputs.size()) {
        std::fprintf(stderr, "velos-server: %s: the session is paused at run %u tick %llu but its next input is at tick %llu\n",
                     file.c_str(), key.first, static_cast<unsigned long long>(key.second),
                     static_cast<unsigned long long>(inputs[next].tick));
        return app::kExitFailure;
      }
      break;  // the live session was stopped here
    }
    host.step();
    if (o.speed > 0.0)
      std::this_thread::sleep_until(wall0 + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(host.sim().time() / o.speed)));
  }
  if (compared != recorded.size() || next != inputs.size()) {
    std::fprintf(stderr, "velos-server: the replay ended at tick %llu with %zu of %zu recorded frames and %zu of %zu inputs reached\n",
                 static_cast<unsigned long long>(host.sim().tick()), compared, recorded.size(), next, inputs.size());
    return app::kExitFailure;
  }
  if (pub) {
    SessionInfo last = host.session_info();
    last.status(SessionStatus::SESSION_FINISHED);
    pub->publish_session(last);
    pub->flush(std::chrono::seconds(2));
  }
  std::printf("replay of %s: %zu frames and %zu inputs, every frame identical to the recording\n", file.c_str(), compared,
              inputs.size());
  return app::kExitOk;
}

}  // namespace velos::server
