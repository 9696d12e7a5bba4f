#pragma once
/// A live session as a timeline: joins as an observer over DDS, reads every tick on the reliable
/// frame topic (as a recorder does), the ship's state and the events, and appends them to a
/// Timeline that a capture renders while the session runs. A thread of its own reads DDS all the
/// while (also while the capture renders), so the server never waits on this reader.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "client/session/SessionClient.hpp"
#include "common/scene/Scene.hpp"
#include "render/timeline/Timeline.hpp"

namespace velos::client {

class LiveTimeline {
 public:
  /// Joins the session on `participant` as observer `name` and waits (up to `join_timeout`) for its
  /// SessionInfo; the scene is `scene_override`, else the file the server names if it exists here.
  /// Throws std::runtime_error if no session answers or the scene cannot be found.
  LiveTimeline(transport::Participant& participant, const std::string& name, std::chrono::milliseconds join_timeout,
               const std::optional<std::filesystem::path>& scene_override);
  ~LiveTimeline();
  LiveTimeline(const LiveTimeline&) = delete;
  LiveTimeline& operator=(const LiveTimeline&) = delete;

  [[nodiscard]] const scene::Scene& scene() const { return scene_; }
  /// Blocks until the timeline covers `t` (true), or the session ended before it or nothing
  /// arrived for `idle` (false).
  bool wait_for(double t, std::chrono::milliseconds idle);
  /// The state at `t`, as the timeline has it now.
  [[nodiscard]] render::ViewState at(double t) const;
  [[nodiscard]] double begin() const;
  [[nodiscard]] double end() const;

 private:
  void poll_loop();
  void on_frame(const WholeFrame& f);
  void on_ship(const ShipState& s);
  void on_event(const Event& e);
  void settle(bool all);
  static constexpr double kEventLag = 0.5;  ///< s of sim time
  [[nodiscard]] bool covers(double t) const { return !timeline_->empty() && timeline_->end() >= t - 1e-9; }

  SessionClient client_;
  scene::Scene scene_;
  mutable std::recursive_mutex mutex_;  ///< guards everything below
  std::condition_variable_any news_;
  std::unique_ptr<render::Timeline> timeline_;
  std::vector<WholeFrame> early_frames_;  ///< before the scene was known
  std::vector<Event> early_events_;
  std::deque<render::Sample> pending_;    ///< frames waiting for their tick's ship state
  std::deque<std::uint64_t> pending_ticks_;
  std::map<std::uint64_t, render::ShipSample> ships_;  ///< by tick, recent; emptied at a reset
  std::uint64_t last_ship_tick_{0};
  double offset_{0.0};                    ///< timeline time of this run's t = 0 (resets)
  double last_sim_time_{0.0};
  /// The old run's time of a reset event not yet followed by a frame of the new run.
  std::optional<double> reset_at_;
  bool frames_ran_ahead_{false};          ///< a new run's frame came before its reset event
  bool finished_{false};
  std::chrono::steady_clock::time_point last_news_{std::chrono::steady_clock::now()};
  bool stop_{false};
  std::thread poller_;
};

}  // namespace velos::client
