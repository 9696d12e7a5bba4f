#include "client/capture/LiveTimeline.hpp"

#include <cstdio>
#include <stdexcept>

#include "common/scene/ScenarioRun.hpp"
#include "common/scene/SceneLoader.hpp"
#include "idl/transport/AgentCodes.hpp"
#include "render/timeline/SessionEvents.hpp"
#include "render/timeline/SourceFiles.hpp"

namespace velos::client {

namespace fs = std::filesystem;

namespace {

ViewOptions capture_view() {
  ViewOptions v;
  v.reliable_frames = true;
  v.ship_history = 256;
  return v;
}

}  // namespace

LiveTimeline::LiveTimeline(transport::Participant& participant, const std::string& name, std::chrono::milliseconds join_timeout,
                           const std::optional<fs::path>& scene_override)
    : client_(participant, capture_view()) {
  // What arrives before the scene (from the SessionInfo) is known is kept: the first frames of a
  // session that starts as soon as this reader matched come then.
  client_.view().on_frame = [this](const WholeFrame& f) { on_frame(f); };
  client_.view().on_ship = [this](const ShipState& s) { on_ship(s); };
  client_.view().on_event = [this](const Event& e) { on_event(e); };
  if (!client_.join(name, Role::ROLE_OBSERVER, join_timeout))
    throw std::runtime_error("no session answered the join within " + std::to_string(static_cast<double>(join_timeout.count()) / 1000.0) +
                             " s (domain, partition, transport?)" + (client_.failure().empty() ? "" : ": " + client_.failure()));
  const SessionInfo info = *client_.view().session();
  poller_ = std::thread([this] { poll_loop(); });
  try {
    fs::path file;
    if (scene_override) file = scene::scene_file(*scene_override);
    else if (!info.scene_file().empty() && fs::exists(info.scene_file())) file = info.scene_file();
    else throw std::runtime_error("the session's scene " + info.scene() + " (" + info.scene_file() + ") is not on this host: give --scene");
    scene_ = scene::load_scene(file, info.scene_case());
    auto timeline = std::make_unique<render::Timeline>(scene_);
    // The wire does not say who belongs to which population: a run's start is deterministic, so
    // it is made here from the scene and seed as the server made it (so are a recording's).
    try {
      const scene::World world = scene::build_world(scene_, nullptr, true);
      timeline->set_groups(render::group_indices(scene_, scene::make_run(scene_, world, info.seed()).group_names));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "warning: the populations of %s could not be made (%s): one colour for all\n", scene_.name.c_str(), e.what());
    }
    for (const auto& p : info.participants())
      if (p.avatar() >= 0) timeline->name(0.0, static_cast<std::uint32_t>(p.avatar()), p.name());
    std::lock_guard lock(mutex_);
    timeline_ = std::move(timeline);
    auto frames = std::move(early_frames_);
    auto events = std::move(early_events_);
    for (const auto& e : events) on_event(e);
    for (const auto& f : frames) on_frame(f);
  } catch (...) {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    poller_.join();
    throw;
  }
}

LiveTimeline::~LiveTimeline() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  if (poller_.joinable()) poller_.join();
  // A capture that ends before the session (--to) says so, rather than waiting to time out.
  if (!finished_) client_.leave();
}

void LiveTimeline::poll_loop() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stop_) return;
    }
    // The callbacks below take the lock themselves, one sample at a time.
    const bool any = client_.wait_and_poll(std::chrono::milliseconds(50));
    std::lock_guard lock(mutex_);
    if (any) last_news_ = std::chrono::steady_clock::now();
    if (client_.view().finished() && !finished_) {
      finished_ = true;
    }
    news_.notify_all();
  }
}

// The callbacks run on the thread that polls (before it starts, on the constructor's) and take
// the lock; the constructor holds it too while it hands the early samples over, so it is recursive.
void LiveTimeline::on_frame(const WholeFrame& f) {
  std::lock_guard lock(mutex_);
  if (!timeline_) {
    early_frames_.push_back(f);
    return;
  }
  if (f.sim_time + 1e-9 < last_sim_time_) {  // a reset: the next run follows one tick after it
    settle(true);                              // what is pending is the old run's
    offset_ += reset_at_.value_or(last_sim_time_) + scene_.dt;
    frames_ran_ahead_ = !reset_at_;
    reset_at_.reset();
  }
  last_sim_time_ = f.sim_time;
  render::Sample s;
  s.t = offset_ + f.sim_time;
  s.agents.reserve(f.agents.size());
  for (const AgentState& a : f.agents)
    s.agents.push_back({a.id(), a.deck(), a.x(), a.y(), a.vx(), a.vy(), a.status(), (a.flags() & transport::agent_flag::kAvatar) != 0});
  pending_.push_back(std::move(s));
  pending_ticks_.push_back(f.tick);
  settle(false);
}

void LiveTimeline::on_ship(const ShipState& s) {
  std::lock_guard lock(mutex_);
  render::ShipSample out;
  out.translation = Vec3(s.translation()[0], s.translation()[1], s.translation()[2]);
  out.rotation = Vec3(s.rotation()[0], s.rotation()[1], s.rotation()[2]);
  // The sea state then: the session's (a state that came before the first SessionInfo takes the
  // first SessionInfo's, in settle()).
  if (const auto& info = client_.view().session()) {
    out.hs = info->hs();
    out.tp = info->tp();
    out.heading = info->heading();
  } else {
    out.hs = -1.0;
  }
  // Ticks go back only at a reset: the old run's states must not stand in for the new run's.
  if (s.tick() + 16 < last_ship_tick_) {
    settle(true);
    ships_.clear();
  }
  last_ship_tick_ = s.tick();
  ships_[s.tick()] = out;
  while (ships_.size() > 4096) ships_.erase(ships_.begin());
  if (timeline_) settle(false);
}

void LiveTimeline::settle(bool all) {
  // The ship's state of a tick is written just after its frame, best effort: a frame waits for it
  // a few frames at most, then takes the nearest state received.
  while (!pending_.empty()) {
    const std::uint64_t tick = pending_ticks_.front();
    auto it = ships_.find(tick);
    if (it == ships_.end() && !all && pending_.size() < 4) return;
    if (it == ships_.end() && !ships_.empty()) {  // the nearest tick's state, before or after
      auto after = ships_.lower_bound(tick);
      if (after == ships_.end()) it = std::prev(after);
      else if (after == ships_.begin()) it = after;
      else it = (after->first - tick) < (tick - std::prev(after)->first) ? after : std::prev(after);
    }
    if (it != ships_.end()) {
      if (it->second.hs < 0) {
        const auto& info = client_.view().session();
        it->second.hs = info ? info->hs() : 0.0;
        it->second.tp = info ? info->tp() : 0.0;
        it->second.heading = info ? info->heading() : 0.0;
      }
      pending_.front().ship.emplace(it->second);
    }
    timeline_->add(std::move(pending_.front()));
    pending_.pop_front();
    pending_ticks_.pop_front();
  }
}

void LiveTimeline::on_event(const Event& e) {
  std::lock_guard lock(mutex_);
  if (!timeline_) {
    early_events_.push_back(e);
    return;
  }
  // Events of a new run may come before its first frame (a poll takes events first): after a
  // reset event, those earlier than the reset are the new run's.
  if (e.kind() == EventKind::EVENT_RESET) {
    if (frames_ran_ahead_) {
      frames_ran_ahead_ = false;
      timeline_->reset(offset_);
    } else {
      reset_at_ = e.sim_time();
      timeline_->reset(offset_ + e.sim_time() + scene_.dt);
    }
  } else if (e.kind() == EventKind::EVENT_FINISHED) {
    finished_ = true;
  } else {
    const bool new_run = reset_at_ && e.sim_time() < *reset_at_ - 1e-9;
    apply_event(*timeline_, e, (new_run ? offset_ + *reset_at_ + scene_.dt : offset_) + e.sim_time());
  }
}

bool LiveTimeline::wait_for(double t, std::chrono::milliseconds idle) {
  std::unique_lock lock(mutex_);
  for (;;) {
    // Events travel on a topic of their own and may come after the frames of their tick: a frame
    // is drawn once the session is kEventLag past it, so that its HUD and doors are complete.
    if (covers(t + kEventLag)) return true;
    if (finished_) {
      // What is still in flight on the reliable topic comes within a moment.
      lock.unlock();
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      lock.lock();
      settle(true);
      return covers(t);
    }
    if (std::chrono::steady_clock::now() - last_news_ > idle) {
      settle(true);
      return covers(t);
    }
    news_.wait_for(lock, std::chrono::milliseconds(100));
  }
}

render::ViewState LiveTimeline::at(double t) const {
  std::lock_guard lock(mutex_);
  return timeline_->at(t);
}

double LiveTimeline::begin() const {
  std::lock_guard lock(mutex_);
  return timeline_->begin();
}

double LiveTimeline::end() const {
  std::lock_guard lock(mutex_);
  return timeline_->end();
}

}  // namespace velos::client
