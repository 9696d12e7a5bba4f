#pragma once
/// A session recording (velos-server --record) as the page replays it: one timeline over the
/// recording's runs (a reset starts a run; the timeline goes on), the frame, ship and events at
/// any time of it. Each browser moves along it on its own (ReplayCursor).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <velos.h>

#include "client/session/FrameAssembler.hpp"
#include "server/recorder/SessionRecording.hpp"

namespace velos::gateway {

class RecordingPlayer {
 public:
  /// Opens `file`. Throws std::runtime_error naming it for anything that is not a recording, or one
  /// without frames.
  explicit RecordingPlayer(const std::filesystem::path& file);

  [[nodiscard]] const server::SessionReader& reader() const { return *reader_; }
  /// s: the timeline's end (its last frame).
  [[nodiscard]] double duration() const { return frames_.back().time; }
  [[nodiscard]] std::size_t frames() const { return frames_.size(); }
  /// The last frame at or before `t` (the first if `t` is before it).
  [[nodiscard]] std::size_t index_at(double t) const;
  [[nodiscard]] double time_of(std::size_t index) const { return frames_[index].time; }
  [[nodiscard]] client::WholeFrame frame(std::size_t index) const;
  /// The "session" message at frame `index`, whose agents are `frame` (as a live session's,
  /// status paused or running).
  [[nodiscard]] std::string session_message(std::size_t index, const client::WholeFrame& frame, bool playing) const;
  /// The "ship" message at frame `index`, or empty if the recording has no ship states.
  [[nodiscard]] std::string ship_message(std::size_t index) const;
  /// The events whose time is in (from, to], as "event" messages in their order.
  [[nodiscard]] std::vector<std::string> events_between(double from, double to) const;

 private:
  struct Frame {
    std::uint32_t run;
    std::uint64_t tick;
    double time;  // s on the timeline
  };
  std::unique_ptr<server::SessionReader> reader_;
  std::vector<Frame> frames_;
  std::vector<std::pair<double, std::string>> events_;  // "event" messages, by time on the timeline
  std::vector<server::RecordedShip> ships_;       // as frames_, when recorded
  std::string scene_, case_;
  std::uint64_t seed_{0};
  double dt_{0.05};
};

/// Where one browser is on the timeline.
struct ReplayCursor {
  double t{0};            ///< s on the timeline
  bool playing{true};
  double speed{1.0};
  std::size_t shown{static_cast<std::size_t>(-1)};  ///< frame index last sent
};

}  // namespace velos::gateway
