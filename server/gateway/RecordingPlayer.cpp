#include "server/gateway/RecordingPlayer.hpp"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "server/gateway/BrowserMessages.hpp"

namespace velos::gateway {

RecordingPlayer::RecordingPlayer(const std::filesystem::path& file)
    : reader_(std::make_unique<server::SessionReader>(file)) {
  dt_ = std::stod(reader_->meta("dt"));
  scene_ = reader_->meta("scene");
  case_ = reader_->meta().count("case") ? reader_->meta("case") : "";
  seed_ = std::stoull(reader_->meta("seed"));
  // Runs follow each other on the timeline, one tick apart.
  double offset = 0, run_end = 0;
  std::uint32_t run = 0;
  std::vector<double> run_offset{0.0};
  for (const auto& [r, tick] : reader_->frame_ticks()) {
    while (run < r) {
      offset = run_end + dt_;
      run_offset.push_back(offset);
      ++run;
    }
    frames_.push_back({r, tick, offset + static_cast<double>(tick) * dt_});
    run_end = frames_.back().time;
  }
  if (frames_.empty()) throw std::runtime_error(file.string() + ": the recording has no frame to replay");
  std::uint32_t event_run = 0;
  for (const Event& e : reader_->events()) {
    // The server makes the new run, then says so: a reset is the first event of its run, at 0.
    if (e.kind() == EventKind::EVENT_RESET) ++event_run;
    const double base = event_run < run_offset.size() ? run_offset[event_run] : run_offset.back();
    events_.emplace_back(base + e.sim_time(), event_message(e));  // encoded once for every browser and every seek
  }
  std::stable_sort(events_.begin(), events_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto ships = reader_->ships();
  if (ships.size() == frames_.size()) ships_ = ships;
}

std::size_t RecordingPlayer::index_at(double t) const {
  // A frame's time is a sum of ticks in floating point: a seek to it exactly must land on it.
  const double at = t + 1e-9;
  const auto it = std::upper_bound(frames_.begin(), frames_.end(), at, [](double v, const Frame& f) { return v < f.time; });
  return it == frames_.begin() ? 0 : static_cast<std::size_t>(it - frames_.begin()) - 1;
}

client::WholeFrame RecordingPlayer::frame(std::size_t i) const {
  client::WholeFrame f;
  f.tick = frames_[i].tick;
  f.sim_time = static_cast<double>(frames_[i].tick) * dt_;
  f.agents = reader_->frame(frames_[i].run, frames_[i].tick);
  return f;
}

std::string RecordingPlayer::session_message(std::size_t i, const client::WholeFrame& frame, bool playing) const {
  SessionInfo info;
  info.scene(scene_);
  info.scene_case(case_);
  info.seed(seed_);
  info.dt(dt_);
  info.tick(frames_[i].tick);
  info.sim_time(frames_[i].time);
  info.status(playing ? SessionStatus::SESSION_RUNNING : SessionStatus::SESSION_PAUSED);
  if (!ships_.empty()) {
    info.hs(ships_[i].hs);
    info.tp(ships_[i].tp);
    info.heading(ships_[i].heading);
  }
  const auto& agents = frame.agents;
  info.agents(static_cast<std::uint32_t>(agents.size()));
  info.arrived(static_cast<std::uint32_t>(std::count_if(agents.begin(), agents.end(), [](const AgentState& a) { return a.status() == 4; })));
  return gateway::session_message(info);
}

std::string RecordingPlayer::ship_message(std::size_t i) const {
  if (ships_.empty()) return {};
  ShipState s;
  s.tick(frames_[i].tick);
  s.sim_time(frames_[i].time);
  for (int k = 0; k < 3; ++k) {
    s.translation()[k] = ships_[i].translation[k];
    s.rotation()[k] = ships_[i].rotation[k];
  }
  return gateway::ship_message(s);
}

std::vector<std::string> RecordingPlayer::events_between(double from, double to) const {
  // Asked for at every poll of every playing browser: found by bisection, not by a walk.
  const auto after = [](double v, const std::pair<double, std::string>& e) { return v < e.first; };
  const auto first = std::upper_bound(events_.begin(), events_.end(), from, after);
  const auto last = std::upper_bound(first, events_.end(), to, after);
  std::vector<std::string> out;
  for (auto it = first; it < last; ++it) out.push_back(it->second);
  return out;
}

}  // namespace velos::gateway
