#pragma once
/// A video of a timeline: frames at fixed steps of sim time, each rendered from the state at its
/// time (interpolated), written to a sink.
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>

#include "render/gl/Renderer.hpp"
#include "render/output/VideoWriter.hpp"
#include "render/scene/Camera.hpp"
#include "render/timeline/Timeline.hpp"

namespace velos::render {

struct FramePlan {
  double fps{25.0};    ///< video frames per second
  double speed{1.0};   ///< sim seconds per video second (2: twice as fast as real time)
  std::optional<double> from, to;  ///< s of sim time; default: the timeline's begin and end
};

/// Sim time of video frame `k` from `begin`.
inline double frame_time(const FramePlan& p, double begin, std::uint64_t k) {
  return begin + static_cast<double>(k) * p.speed / p.fps;
}

/// More frames than this in one capture (46 days of video at 25 fps) is a mistake.
inline constexpr std::uint64_t kMaxFrames = 100'000'000;

/// Frames from `begin` to `end` inclusive of both ends where they fall on a frame. Throws
/// std::invalid_argument beyond kMaxFrames.
std::uint64_t frame_count(const FramePlan& p, double begin, double end);

struct CaptureHooks {
  /// Blocks until the timeline covers sim time `t`; false if it never will (the source ended).
  /// Unset: a file's timeline, complete already.
  std::function<bool(double t)> wait_for;
  /// After each frame: frames written, frames planned (0 if unknown, live), its sim time.
  std::function<void(std::uint64_t done, std::uint64_t total, double t)> progress;
};

/// What a capture reads its states from: a timeline, or a live one behind a lock.
struct StateSource {
  std::function<ViewState(double t)> at;
  std::function<double()> begin, end;
};
/// The states of a timeline (kept by reference).
StateSource states_of(const Timeline& timeline);

/// Renders the planned frames of `source` into `sink`; returns the frames written. For a live
/// source (hooks.wait_for set) the end is where the source ends or `plan.to`.
std::uint64_t capture(Renderer& renderer, const DeckModel& model, const StateSource& source, Camera& camera, const FramePlan& plan,
                      FrameSink& sink, const CaptureHooks& hooks = {});

}  // namespace velos::render
