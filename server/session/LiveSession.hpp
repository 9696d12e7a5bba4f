#pragma once
/// The server's loop: between ticks it applies what clients sent, then steps, publishes and
/// records. Paced to the wall clock at the session's speed, or as fast as it goes.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "idl/transport/Participant.hpp"
#include "server/dds/InputIntake.hpp"
#include "server/session/SessionHost.hpp"

namespace velos::server {

struct LiveOptions {
  std::uint64_t publish_every{5};  ///< ticks between published frames
  std::optional<std::filesystem::path> record;
  std::map<std::string, std::string> meta;  ///< written into the recording
  IntakeOptions intake;
  int wait_subscribers{0};   ///< start stepping only when this many subscribers matched ...
  double wait_timeout{10.0}; ///< ... within this many s (else exit status 1)
};

/// The ticks between frames for `rate` frames per simulated second at `dt`.
[[nodiscard]] std::uint64_t publish_interval(double rate, double dt);

/// Runs `host` until it finishes or `stop` is set (a signal). Returns the exit status.
int run_live_session(SessionHost& host, transport::Participant& participant, const LiveOptions& options,
                     const std::atomic<bool>& stop);

}  // namespace velos::server
