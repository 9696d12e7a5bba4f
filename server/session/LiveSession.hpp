#pragma once
/// The server's loop: between ticks it applies what clients sent, then steps, publishes and
/// records. Paced to the wall clock at the session's speed, or as fast as it goes.
#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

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
  /// s of wall-clock time between checkpoints: commits of the recording with the session's place.
  /// A server killed loses what came after the last (velos-server --resume goes on from it).
  double checkpoint_every{1.0};
  /// Go on writing `record` (a resumed session: the host is already at the checkpoint), and the
  /// clients the session had, by the DDS participant they joined from.
  bool resume{false};
  std::map<std::string, std::array<std::uint8_t, 12>> joined_from;
  std::vector<Input> applied;  ///< the inputs applied again up to the checkpoint
};

/// The ticks between frames for `rate` frames per simulated second at `dt`.
[[nodiscard]] std::uint64_t publish_interval(double rate, double dt);

/// Runs `host` until it finishes or `stop` is set (a signal). Returns the exit status.
int run_live_session(SessionHost& host, transport::Participant& participant, const LiveOptions& options,
                     const std::atomic<bool>& stop);

}  // namespace velos::server
