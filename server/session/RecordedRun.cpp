#include "server/session/RecordedRun.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

#include "common/scene/SceneLoader.hpp"

namespace velos::server {

namespace {
std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

std::map<std::string, std::string> recording_meta(const scene::Scene& sc, const HostOptions& o) {
  return {{"scene_file", std::filesystem::absolute(sc.file).string()},
          {"scene_text", file_text(sc.file)},
          {"scene", sc.name},
          {"case", sc.case_name},
          {"seed", std::to_string(o.seed)},
          {"dt", std::to_string(sc.dt)},
          {"wait_start", o.wait_start ? "1" : "0"},
          {"avatar_speed", std::to_string(o.avatar_speed)},
          {"speed", std::to_string(o.speed)},
          {"recorded_at", utc_now()}};
}

std::unique_ptr<SessionHost> host_of_recording(const SessionReader& rec) {
  const std::filesystem::path scene_file = rec.meta("scene_file");
  if (const auto it = rec.meta().find("scene_text"); it != rec.meta().end() && file_text(scene_file) != it->second)
    std::fprintf(stderr, "warning: %s changed since the session was recorded; what is computed from it may differ\n",
                 scene_file.c_str());
  HostOptions ho;
  ho.seed = std::stoull(rec.meta("seed"));
  ho.wait_start = rec.meta("wait_start") == "1";
  ho.avatar_speed = std::stod(rec.meta("avatar_speed"));
  if (const auto it = rec.meta().find("speed"); it != rec.meta().end()) ho.speed = std::stod(it->second);
  return std::make_unique<SessionHost>(scene::load_scene(scene_file, rec.meta("case")), ho);
}

std::string run_recorded_inputs(SessionHost& host, const std::vector<RecordedInput>& inputs, const RecordedRunHooks& hooks) {
  std::size_t next = 0;
  for (;;) {
    const std::pair key{host.resets(), host.sim().tick()};
    if (hooks.at_tick && !hooks.at_tick(host)) return "stopped at tick " + std::to_string(key.second);
    // Live, these may have come over several turns of the loop while the session was paused: no
    // step was taken between them, so applying them together is the same.
    // A reset among them starts the run again at tick 0: the inputs recorded after it in the same
    // turn carry the new (run, tick), so the key is read again before each.
    while (next < inputs.size() && inputs[next].run == host.resets() && inputs[next].tick == host.sim().tick()) {
      const RecordedInput& in = inputs[next++];
      if (in.input) host.apply(*in.input);
      else host.time_out(in.participant);
    }
    if (hooks.after_inputs) hooks.after_inputs(host);
    if (hooks.until && key == *hooks.until && (next == inputs.size() || inputs[next].run != key.first ||
                                               inputs[next].tick != key.second))
      return next == inputs.size() ? std::string() : "inputs were recorded after the checkpoint";
    if (host.finished()) break;
    if (!host.wants_step()) {
      if (next < inputs.size())
        return "the session is paused at run " + std::to_string(key.first) + " tick " + std::to_string(key.second) +
               " but its next input is at tick " + std::to_string(inputs[next].tick);
      break;  // the live session was stopped here (a signal)
    }
    host.step();
    if (hooks.after_step) hooks.after_step(host);
  }
  if (next != inputs.size())
    return "the session ended with " + std::to_string(inputs.size() - next) + " of its " + std::to_string(inputs.size()) +
           " recorded inputs not applied";
  return {};
}

}  // namespace velos::server
