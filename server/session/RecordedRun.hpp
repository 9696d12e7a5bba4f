#pragma once
/// The recorded inputs of a session applied again, each at its recorded tick, to a host built from
/// the recording's scene and seed: what a replay and a report of a recording both run.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "server/recorder/SessionRecording.hpp"
#include "server/session/SessionHost.hpp"

namespace velos::server {

/// What a recording keeps of its session to build it again (its meta rows): the scene file's
/// absolute path and text, case, seed, dt, the host's options, the time it was made (UTC).
std::map<std::string, std::string> recording_meta(const scene::Scene& scene, const HostOptions& options);

/// The host of the recorded session at tick 0, before any input (from recording_meta's rows).
std::unique_ptr<SessionHost> host_of_recording(const SessionReader& recording);

struct RecordedRunHooks {
  /// At every tick, before that tick's inputs (where a recorded frame was taken). False stops.
  std::function<bool(const SessionHost&)> at_tick;
  /// After that tick's inputs were applied.
  std::function<void(SessionHost&)> after_inputs;
  /// After each step.
  std::function<void(const SessionHost&)> after_step;
  /// Stop once the inputs of this (run, tick) are applied (a resume's checkpoint), not stepping on.
  std::optional<std::pair<std::uint32_t, std::uint64_t>> until;
};

/// Steps `host` through the recorded inputs until the session ends as it ended live. Returns an
/// empty string, or why the recording cannot be followed (or that a hook stopped it).
std::string run_recorded_inputs(SessionHost& host, const std::vector<RecordedInput>& inputs, const RecordedRunHooks& hooks);

}  // namespace velos::server
