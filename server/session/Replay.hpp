#pragma once
/// A recorded session run again: the recorded inputs applied at their recorded ticks to a session
/// built from the recorded scene and seed. Every frame it computes is compared with the recorded
/// one, field by field; the first difference is reported. Optionally published over DDS like a
/// live session, so that clients can watch it.
#include <filesystem>

#include "idl/transport/Participant.hpp"

namespace velos::server {

struct ReplayOptions {
  double speed{0.0};  ///< simulated s per wall-clock s; 0: as fast as possible
  int wait_subscribers{0};
  double wait_timeout{10.0};
};

/// Returns 0 if every recorded frame was reproduced exactly, 1 if one differs (or the recording
/// ends inconsistently), and throws std::runtime_error / scene::InputError for an unreadable one.
/// `participant` may be null (verify only).
int replay_session(const std::filesystem::path& recording, transport::Participant* participant, const ReplayOptions& options);

}  // namespace velos::server
