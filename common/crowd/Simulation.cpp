#include "common/crowd/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/crowd/VelocityUpdate.hpp"
#include "common/crowd/behaviours/Alignment.hpp"
#include "common/crowd/behaviours/Arrive.hpp"
#include "common/crowd/behaviours/Cohesion.hpp"
#include "common/crowd/behaviours/CollisionAvoidance.hpp"
#include "common/crowd/behaviours/Containment.hpp"
#include "common/crowd/behaviours/Evade.hpp"
#include "common/crowd/behaviours/Flee.hpp"
#include "common/crowd/behaviours/Inclination.hpp"
#include "common/crowd/behaviours/LeaderFollow.hpp"
#include "common/crowd/behaviours/ObstacleAvoidance.hpp"
#include "common/crowd/behaviours/OffsetArrive.hpp"
#include "common/crowd/behaviours/OffsetEvade.hpp"
#include "common/crowd/behaviours/OffsetFlee.hpp"
#include "common/crowd/behaviours/OffsetPursuit.hpp"
#include "common/crowd/behaviours/OffsetSeek.hpp"
#include "common/crowd/behaviours/PathFollowing.hpp"
#include "common/crowd/behaviours/Pursuit.hpp"
#include "common/crowd/behaviours/Queue.hpp"
#include "common/crowd/behaviours/Seek.hpp"
#include "common/crowd/behaviours/Separation.hpp"
#include "common/crowd/behaviours/Wander.hpp"
#include "common/math/Angle.hpp"
#include "common/math/Random.hpp"
#include "common/nav/Polygon.hpp"
#include "common/ship/Tipping.hpp"

namespace velos::crowd {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

double max_of(const PiecewiseLinear& f) {
  double m = 1.0;
  for (const auto& p : f.points()) m = std::max(m, p.second);
  return m;
}

double grid_cell(const std::vector<Mind>& minds, const MotionEffects& e) {
  double r = 0.0;
  for (const auto& m : minds) r = std::max(r, m.neighbourhood_radius());
  // The separation radius may grow with the tipping severity if so configured.
  return std::max(1.0, r) * (e.tipping ? max_of(e.tipping_model.separation_radius) : 1.0);
}

double severity_of(double t, double slow, double stop) { return std::clamp((t - slow) / (stop - slow), 0.0, 1.0); }

}  // namespace

Simulation::Simulation(Crowd crowd, std::vector<Mind> minds, std::shared_ptr<const ship::MotionSource> motion,
                       SimulationConfig config, const Navigation* navigation)
    : crowd_(std::move(crowd)),
      minds_(std::move(minds)),
      motion_(std::move(motion)),
      config_(std::move(config)),
      navigation_(navigation),
      pool_(config_.threads),
      grid_(grid_cell(minds_, config_.effects)),
      density_radius_(std::min(config_.speed_density.radius, grid_cell(minds_, config_.effects))) {
  if (!(config_.dt > 0.0)) throw std::invalid_argument("Simulation: dt must be positive");
  if (!motion_) throw std::invalid_argument("Simulation: a motion source is required");
  if (minds_.empty()) throw std::invalid_argument("Simulation: at least one mind is required");
  const std::size_t n = crowd_.size();
  followers_.resize(n);
  slot_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (crowd_.id[i] != i) throw std::invalid_argument("Simulation: agents must come in id order");
    slot_of_[i] = static_cast<std::uint32_t>(i);
    if (crowd_.mind[i] >= minds_.size()) throw std::invalid_argument("Simulation: agent with an unknown mind");
    const std::int32_t l = crowd_.leader[i];
    if (l != kNoLeader) {
      if (l < 0 || static_cast<std::size_t>(l) >= n || static_cast<std::size_t>(l) == i)
        throw std::invalid_argument("Simulation: agent with an invalid leader");
      followers_[static_cast<std::size_t>(l)].push_back(static_cast<std::uint32_t>(i));
    }
  }
  std::uint16_t max_deck = 0;
  for (auto d : crowd_.deck) max_deck = std::max(max_deck, d);
  for (const auto& [d, z] : config_.deck_height) max_deck = std::max(max_deck, d);
  deck_z_.assign(static_cast<std::size_t>(max_deck) + 1, 0.0);
  for (const auto& [d, z] : config_.deck_height) deck_z_[d] = z;

  for (const auto& m : minds_)
    for (const auto& b : m.behaviours) looks_at_corners_ = looks_at_corners_ || b.kind == BehaviourKind::CollisionAvoidance;
  next_wander_angle_ = crowd_.wander_angle;
  next_rng_state_ = crowd_.rng_state;
  resize_scratch();
  ship_ = motion_->at(0.0);
  fill_motion_window();
  if (config_.alarm_at_start) sound_alarm();
}

void Simulation::fill_motion_window() {
  // The window is filled from the motion source before now, so that the first walkers meet the
  // sea the ship is already in, not a calm that builds up over the window.
  if (!uses_motion_window()) return;
  const auto n = static_cast<std::size_t>(std::ceil(config_.effects.inclination_model.walking->window / config_.dt - 1e-9));
  motion_window_ = ship::AccelerationWindow(n);
  const double t = time();
  for (std::size_t k = n - 1; k >= 1; --k) motion_window_.push(motion_->at(t - static_cast<double>(k) * config_.dt));
}

void Simulation::resize_scratch() {
  const std::size_t n = crowd_.size();
  on_deck_.resize(n, 1);
  speed_factor_.resize(n, 1.0);
  zone_factor_.resize(n, 1.0);
  severity_.resize(n, 0.0);
  guide_factor_.resize(n, 1.0);
  next_plan_time_.resize(n, 0.0);
  next_velocity_.resize(n, Vec2::Zero());
  apart_velocity_.resize(n, Vec2::Zero());
  next_wander_angle_.resize(n, 0.0);
  next_rng_state_.resize(n, 0);
  followers_.resize(n);
  slot_of_.resize(n);
  avatar_command_.resize(n);
  points_.resize(static_cast<Eigen::Index>(n));
}

std::optional<std::uint32_t> Simulation::reusable_avatar() const {
  if (config_.avatar_reuse_after < 0.0) return std::nullopt;
  const auto wait = static_cast<std::uint64_t>(std::ceil(config_.avatar_reuse_after / config_.dt - 1e-9));
  std::optional<std::uint32_t> best;
  std::uint64_t best_tick = 0;
  for (const auto& [id, left] : removed_at_)  // in id order: the lowest of those that left first
    if (tick_ >= left + wait && (!best || left < best_tick)) best = id, best_tick = left;
  return best;
}

std::uint32_t Simulation::add_avatar(AgentSpec spec) {
  if (spec.deck >= deck_z_.size()) throw std::invalid_argument("Simulation: an avatar on an unknown deck");
  if (!(spec.max_speed > 0.0)) throw std::invalid_argument("Simulation: an avatar's max_speed must be positive");
  spec.role = AgentRole::Avatar;
  spec.leader = kNoLeader;
  spec.goal = spec.position;
  spec.goal_deck = spec.deck;
  std::uint32_t id = 0;
  std::size_t slot = 0;
  if (const auto reuse = reusable_avatar()) {
    id = *reuse;
    slot = slot_of_[id];
    removed_at_.erase(id);
    crowd_.assign(slot, spec);
    speed_factor_[slot] = 1.0;
    zone_factor_[slot] = 1.0;
    severity_[slot] = 0.0;
    guide_factor_[slot] = 1.0;
    next_plan_time_[slot] = 0.0;
    next_velocity_[slot] = Vec2::Zero();
    apart_velocity_[slot] = Vec2::Zero();
  } else {
    slot = crowd_.add(spec);
    id = static_cast<std::uint32_t>(slot_of_.size());
    resize_scratch();
    slot_of_[id] = static_cast<std::uint32_t>(slot);
    ++avatars_;
  }
  crowd_.status[slot] = AgentStatus::Moving;
  crowd_.needs_plan[slot] = 0;
  crowd_.start_time[slot] = time();
  next_wander_angle_[slot] = crowd_.wander_angle[slot];
  next_rng_state_[slot] = crowd_.rng_state[slot];
  avatar_command_[id] = AvatarCommand{};
  return id;
}

bool Simulation::is_present_avatar(std::uint32_t id) const {
  if (id >= slot_of_.size()) return false;
  const std::size_t i = slot_of_[id];
  return crowd_.role[i] == AgentRole::Avatar && crowd_.status[i] != AgentStatus::Removed;
}

void Simulation::set_avatar_command(std::uint32_t id, const AvatarCommand& command) {
  if (!is_present_avatar(id)) throw std::invalid_argument("Simulation: no such avatar");
  if (!command.value.allFinite()) throw std::invalid_argument("Simulation: avatar command must be finite");
  avatar_command_[id] = command;
}

void Simulation::remove_avatar(std::uint32_t id) {
  if (!is_present_avatar(id)) throw std::invalid_argument("Simulation: no such avatar");
  const std::size_t i = slot_of_[id];
  crowd_.status[i] = AgentStatus::Removed;
  crowd_.velocity[i] = Vec2::Zero();
  avatar_command_[id] = AvatarCommand{};
  removed_at_[id] = tick();
}

std::optional<std::uint64_t> Simulation::removed_at(std::uint32_t id) const {
  const auto it = removed_at_.find(id);
  if (it == removed_at_.end()) return std::nullopt;
  return it->second;
}

void Simulation::redirect(std::span<const std::uint32_t> ids, std::uint16_t deck, const Vec2& goal) {
  for (std::uint32_t id : ids) {
    if (id >= slot_of_.size()) throw std::invalid_argument("Simulation: redirect of an unknown agent");
    const std::size_t i = slot_of_[id];
    if (crowd_.role[i] == AgentRole::Avatar || crowd_.status[i] == AgentStatus::Arrived) continue;
    crowd_.goal[i] = goal;
    crowd_.goal_deck[i] = deck;
    crowd_.needs_plan[i] = 1;
    next_plan_time_[i] = 0.0;
  }
}

void Simulation::set_navigation(const Navigation* navigation) {
  navigation_ = navigation;
  topology_changed();
}

void Simulation::set_motion(std::shared_ptr<const ship::MotionSource> motion) {
  if (!motion) throw std::invalid_argument("Simulation: a motion source is required");
  motion_ = std::move(motion);
  fill_motion_window();
}

double Simulation::density_factor(std::size_t i, std::span<const Nearby> near) const {
  const SpeedDensity& sd = config_.speed_density;
  if (!sd.enabled) return 1.0;
  // The others on its deck within the radius: ahead of it when it walks (those behind do not
  // hold it back), all round when it stands. The radius is at most the grid's cell size.
  const Vec2 p = crowd_.position[i];
  const double speed = crowd_.velocity[i].norm();
  const Vec2 ahead = speed > 0.05 ? Vec2(crowd_.velocity[i] / speed) : Vec2(Vec2::Zero());
  const double r = density_radius_;
  const double r2 = r * r;
  int n = 0;
  for (const Nearby& o : near)
    if (o.distance2 <= r2 && (o.position - p).dot(ahead) >= 0.0) ++n;
  const double area = std::numbers::pi * r * r * (ahead.isZero() ? 1.0 : 0.5);
  return sd.factor(static_cast<double>(n) / area);
}

Vec2 Simulation::avatar_velocity(std::size_t i) const {
  const AvatarCommand& c = avatar_command_[crowd_.id[i]];
  const double vmax = crowd_.max_speed[i];
  Vec2 v = c.value;
  if (c.mode == AvatarCommand::Mode::Target) {
    // Straight at the target, slowing over the last metre, stopping within 5 cm of it.
    const Vec2 to = c.value - crowd_.position[i];
    const double d = to.norm();
    v = d < 0.05 ? Vec2(Vec2::Zero()) : Vec2(to * (vmax * std::min(1.0, d) / d));
  }
  if (const double s = v.norm(); s > vmax) v *= vmax / s;
  // An avatar never walks into a wall: a step that would leave the walkable area is not taken.
  if (const nav::DistanceField* walls = navigation_ ? navigation_->walls(crowd_.deck[i]) : nullptr;
      walls && walls->distance(crowd_.position[i] + v * config_.dt) <= 0.0)
    return Vec2::Zero();
  return v;
}

void Simulation::sound_alarm() {
  if (alarm_time_ >= 0.0) return;
  alarm_time_ = time();
  for (auto& s : crowd_.status)
    if (s == AgentStatus::Waiting) s = AgentStatus::Responding;
}

void Simulation::topology_changed() {
  std::fill(crowd_.needs_plan.begin(), crowd_.needs_plan.end(), std::uint8_t{1});
  std::fill(next_plan_time_.begin(), next_plan_time_.end(), 0.0);
}

void Simulation::step() {
  events_.swap(pending_events_);
  pending_events_.clear();
  reorder_for_locality();
  sample_ship_motion();
  start_agents();
  replan_stuck();
  plan_routes();
  rebuild_neighbours();
  apply_ship_motion_effects();
  apply_speed_zones();
  guide_groups();
  update_corners();
  if (config_.body_radius > 0.0) prepare_body_candidates();
  pool_.parallel_for(crowd_.size(), [this](std::size_t b, std::size_t e) { compute_next_velocities(b, e); });
  if (config_.body_radius > 0.0) separate_bodies();
  commit_and_detect_arrivals();
  ++tick_;
}

void Simulation::reorder_for_locality() {
  const std::size_t n = crowd_.size();
  if (config_.reorder_interval == 0 || n < config_.reorder_min_agents || tick_ % config_.reorder_interval != 0)
    return;
  // The grid of the last tick lists the agents on deck cell by cell; the others follow in slot
  // order. At the first tick there is no last tick: build it now (a crowd may start in any order).
  if (tick_ == 0) rebuild_neighbours();
  std::vector<std::uint32_t> order(grid_.order().begin(), grid_.order().end());
  std::vector<std::uint8_t> listed(n, 0);
  for (std::uint32_t i : order) listed[i] = 1;
  for (std::size_t i = 0; i < n; ++i)  // off the grid: on a stair, arrived, or added since
    if (!listed[i]) order.push_back(static_cast<std::uint32_t>(i));
  crowd_.permute(order);
  std::vector<double> plan_time(n);
  for (std::size_t k = 0; k < n; ++k) plan_time[k] = next_plan_time_[order[k]];
  next_plan_time_ = std::move(plan_time);
  for (std::size_t k = 0; k < n; ++k) slot_of_[crowd_.id[k]] = static_cast<std::uint32_t>(k);
}

void Simulation::sample_ship_motion() {
  ship_ = motion_->at(time());
  if (uses_motion_window()) motion_window_.push(ship_);
}

void Simulation::start_agents() {
  if (alarm_time_ < 0.0) return;
  const double t = time();
  for (std::size_t i = 0; i < crowd_.size(); ++i)
    if (crowd_.status[i] == AgentStatus::Responding && t >= alarm_time_ + crowd_.response_time[i]) {
      crowd_.status[i] = AgentStatus::Moving;
      crowd_.start_time[i] = t;
      events_.push_back({tick_, crowd_.id[i], EventKind::Started});
    }
}

bool Simulation::alone(std::size_t i) const {
  bool someone = false;
  grid_.for_each_within(crowd_.position[i], config_.stuck_alone_radius, [&](std::uint32_t j, const Vec2&) {
    someone = someone || j != i;
  }, crowd_.deck[i]);
  return !someone;
}

void Simulation::replan_stuck() {
  if (!navigation_ || !(config_.stuck_interval > 0.0)) return;
  const auto every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(config_.stuck_interval / config_.dt)));
  if (tick_ % every != 0) return;
  const Vec2 none = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  stuck_check_.resize(slot_of_.size(), none);
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    const std::uint32_t id = crowd_.id[i];
    const bool walking = crowd_.status[i] == AgentStatus::Moving && crowd_.role[i] != AgentRole::Avatar &&
                         crowd_.on_stair[i] == kNoStair && !crowd_.needs_plan[i] && !crowd_.path[i].empty();
    if (!walking) {
      stuck_check_[id] = none;
      continue;
    }
    // NaN compares false: a walker seen for the first time is only noted. The grid is the last
    // tick's, as everything this step reads.
    if ((crowd_.position[i] - stuck_check_[id]).norm() < config_.stuck_distance && alone(i)) {
      crowd_.needs_plan[i] = 1;
      next_plan_time_[i] = 0.0;
    }
    stuck_check_[id] = crowd_.position[i];
  }
}

void Simulation::plan_routes() {
  const double t = time();
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    if (!crowd_.needs_plan[i] || crowd_.status[i] == AgentStatus::Arrived || crowd_.role[i] == AgentRole::Avatar ||
        t < next_plan_time_[i])
      continue;
    if (!navigation_) {  // open deck: straight to the goal
      crowd_.path[i].clear();
      crowd_.needs_plan[i] = 0;
      continue;
    }
    auto leg = navigation_->plan_leg(crowd_.deck[i], crowd_.position[i], crowd_.goal_deck[i], crowd_.goal[i]);
    if (leg && leg->corners.size() >= 2) {
      crowd_.path[i] = std::move(leg->corners);
      crowd_.path_cursor[i] = 1;
      crowd_.route_stair[i] = leg->stair;
      crowd_.needs_plan[i] = 0;
    } else {
      if (next_plan_time_[i] == 0.0) events_.push_back({tick_, crowd_.id[i], EventKind::NoRoute});
      crowd_.path[i].clear();
      crowd_.route_stair[i] = kNoStair;
      next_plan_time_[i] = t + config_.replan_interval;
    }
  }
}

void Simulation::rebuild_neighbours() {
  // Everyone still on board is an obstacle to the others, moving or not; arrived agents have left.
  // People on a stair are off the decks' grids.
  for (std::size_t i = 0; i < crowd_.size(); ++i)
    on_deck_[i] = crowd_.status[i] != AgentStatus::Arrived && crowd_.status[i] != AgentStatus::Removed &&
                  crowd_.on_stair[i] == kNoStair;
  grid_.rebuild(crowd_.position, on_deck_, crowd_.deck);
}

void Simulation::set_speed_zones(std::vector<SpeedZone> zones) {
  for (const SpeedZone& z : zones)
    if (!(z.factor > 0.0 && z.factor <= 1.0)) throw std::invalid_argument("Simulation: a speed zone's factor must be in (0, 1]");
  speed_zones_ = std::move(zones);
}

void Simulation::apply_speed_zones() {
  if (zone_factors_set_) std::fill(zone_factor_.begin(), zone_factor_.end(), 1.0);
  zone_factors_set_ = false;
  if (speed_zones_.empty()) return;
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    if (crowd_.on_stair[i] != kNoStair || crowd_.role[i] == AgentRole::Avatar) continue;
    const Vec2& p = crowd_.position[i];
    for (const SpeedZone& z : speed_zones_)
      if (z.deck == crowd_.deck[i] && (p.array() >= z.min.array()).all() && (p.array() <= z.max.array()).all() &&
          (z.outline.empty() || nav::polygon_contains(z.outline, p))) {
        speed_factor_[i] *= z.factor;
        zone_factor_[i] *= z.factor;
        zone_factors_set_ = true;
      }
  }
}

void Simulation::apply_ship_motion_effects() {
  const MotionEffects& fx = config_.effects;
  std::fill(speed_factor_.begin(), speed_factor_.end(), 1.0);
  std::fill(severity_.begin(), severity_.end(), 0.0);

  if (fx.inclination) {
    const auto inc = ship::inclination(ship_, fx.tipping_model.person.g);
    const InclinationModel& m = fx.inclination_model;
    g_p_ = inc.g_p;
    lambda_ = inc.phi >= m.phi_low && inc.phi <= m.phi_high ? m.lambda(inc.phi) : 0.0;
    too_steep_ = inc.phi > m.phi_high;
    if (too_steep_) std::fill(speed_factor_.begin(), speed_factor_.end(), 0.0);
    else if (m.walking) walking_speed_factors(*m.walking, inc.phi);
  }
  if (!fx.tipping) return;

  const TippingModel& m = fx.tipping_model;
  const std::size_t n = crowd_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    points_.x[k] = crowd_.position[i].x();
    points_.y[k] = crowd_.position[i].y();
    points_.z[k] = deck_z_[crowd_.deck[i]];
  }
  ship::evaluate_points(ship_, points_, m.person, tipping_);
  const double t = time();
  for (std::size_t i = 0; i < n; ++i) {
    AgentStatus& st = crowd_.status[i];
    if ((st != AgentStatus::Moving && st != AgentStatus::Interrupted) || crowd_.role[i] == AgentRole::Avatar) continue;
    const auto k = static_cast<Eigen::Index>(i);
    const double lat = std::max(tipping_.lat_port[k], tipping_.lat_stbd[k]);
    const double lon = std::max(tipping_.lon_aft[k], tipping_.lon_fore[k]);
    const bool over = lat > m.lat_stop || lon > m.lon_stop;
    const std::uint32_t id = crowd_.id[i];
    if (over && !crowd_.over_threshold[i]) {  // a new MII: each crossing counts once
      ++crowd_.mii_count[i];
      if (st == AgentStatus::Moving) events_.push_back({tick_, id, EventKind::MiiStarted});
      st = AgentStatus::Interrupted;
    }
    if (st == AgentStatus::Interrupted) {
      if (over) crowd_.recovered_at[i] = kNever;
      else if (crowd_.over_threshold[i]) crowd_.recovered_at[i] = t + m.recovery_time;
      if (!over && t >= crowd_.recovered_at[i]) {
        st = AgentStatus::Moving;
        events_.push_back({tick_, id, EventKind::MiiEnded});
      }
    }
    crowd_.over_threshold[i] = over;
    speed_factor_[i] *= std::min(speed_factor(lat, m.lat_slow, m.lat_stop), speed_factor(lon, m.lon_slow, m.lon_stop));
    severity_[i] = std::max(severity_of(lat, m.lat_slow, m.lat_stop), severity_of(lon, m.lon_slow, m.lon_stop));
  }
}

void Simulation::walking_speed_factors(const TiltedWalking& w, double phi) {
  // Each walker's measured slow-down on this tilt, in the direction it walks (its velocity, or
  // along its route when it stands), times the one of the motion at its position.
  const bool tilted = phi >= config_.effects.inclination_model.phi_low && g_p_.norm() > 0.0;
  const Vec2 downslope = tilted ? Vec2(g_p_.normalized()) : Vec2(Vec2::UnitX());
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    if (crowd_.status[i] != AgentStatus::Moving || crowd_.role[i] == AgentRole::Avatar || crowd_.on_stair[i] != kNoStair) continue;
    double f = 1.0;
    if (tilted) {
      Vec2 heading = crowd_.velocity[i];
      if (heading.norm() < 0.05) heading = next_corner(i) - crowd_.position[i];  // standing: the way its route goes on
      if (heading.norm() > 1e-9) f = tilt_speed_factor(w, phi, downslope, heading.normalized());
      else f = w.across(phi);  // no way to go: as across the slope
    }
    const Vec3 r(crowd_.position[i].x(), crowd_.position[i].y(), deck_z_[crowd_.deck[i]]);
    speed_factor_[i] *= f * w.dynamic(motion_window_.horizontal_rms(r));
  }
}

Vec2 Simulation::next_corner(std::size_t i) const {
  // The route's next corner on this deck; the goal only without a route (it may be on another deck).
  const auto& path = crowd_.path[i];
  return path.empty() ? crowd_.goal[i] : path[std::min<std::size_t>(crowd_.path_cursor[i], path.size() - 1)];
}

void Simulation::update_corners() {
  if (!looks_at_corners_) return;
  corner_.resize(crowd_.size());
  facing_sector_.resize(crowd_.size());
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    if (crowd_.status[i] != AgentStatus::Moving || crowd_.role[i] == AgentRole::Avatar)
      corner_[i] = crowd_.position[i] + crowd_.velocity[i];  // the way they move
    else
      corner_[i] = next_corner(i);
    facing_sector_[i] = facing_sector(corner_[i] - crowd_.position[i]);
  }
  grid_.tag_cells(facing_sector_);  // Collision Avoidance skips the cells where nobody faces its way
}

void Simulation::guide_groups() {
  // A crew member leading a group slows down when a follower falls behind, and waits for them.
  std::fill(guide_factor_.begin(), guide_factor_.end(), 1.0);
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    const auto& followers = followers_[crowd_.id[i]];
    if (crowd_.role[i] != AgentRole::Crew || followers.empty()) continue;
    double farthest = 0.0;
    for (std::uint32_t id : followers) {
      const std::size_t f = slot_of_[id];
      if (crowd_.status[f] != AgentStatus::Arrived && crowd_.deck[f] == crowd_.deck[i])
        farthest = std::max(farthest, (crowd_.position[f] - crowd_.position[i]).norm());
    }
    guide_factor_[i] = std::clamp(2.0 - farthest / config_.crew_wait_distance, 0.0, 1.0);
  }
}

void Simulation::note_body_candidates(std::size_t i, std::span<const Nearby> near, double gathered_radius) {
  if (body_reach_ > gathered_radius) {
    body_candidate_count_[i] = kBodyLookUp;
    return;
  }
  const double r2 = body_reach_ * body_reach_;
  std::uint8_t count = 0;
  for (const Nearby& o : near) {
    if (o.distance2 > r2) continue;
    if (count == kBodyCandidates) {
      count = kBodyLookUp;
      break;
    }
    body_candidates_[i * kBodyCandidates + count++] = o.index;
  }
  body_candidate_count_[i] = count;
}

void Simulation::compute_next_velocities(std::size_t begin, std::size_t end) {
  Neighbours around{crowd_.position, crowd_.velocity, crowd_.deck, crowd_.group, grid_, corner_};
  // Each walker's neighbours within the grid's cell (the largest radius its circle queries use:
  // separation, queue, cohesion, alignment, speed-density), walked once and filtered by each.
  std::vector<Nearby> near;
  near.reserve(64);
  around.gathered_radius = grid_.cell_size();
  const MotionEffects& fx = config_.effects;
  const double dt = config_.dt;
  for (std::size_t i = begin; i < end; ++i) {
    next_wander_angle_[i] = crowd_.wander_angle[i];
    next_rng_state_[i] = crowd_.rng_state[i];
    if (crowd_.status[i] != AgentStatus::Moving || crowd_.on_stair[i] != kNoStair) {
      next_velocity_[i] = Vec2::Zero();  // on a stair the position follows the stair (commit)
      continue;
    }
    if (crowd_.role[i] == AgentRole::Avatar) {
      next_velocity_[i] = avatar_velocity(i);
      continue;
    }
    const Mind& mind = minds_[crowd_.mind[i]];
    AgentView a{i, crowd_.position[i], crowd_.velocity[i], crowd_.max_speed[i] * speed_factor_[i] * guide_factor_[i],
                mind.relaxation_time, crowd_.deck[i], crowd_.group[i], crowd_.goal[i]};
    gather_near(grid_, a, around.gathered_radius, near);
    around.gathered = near;
    around.gathered_for = i;
    if (config_.body_radius > 0.0) note_body_candidates(i, near, around.gathered_radius);
    a.max_speed *= density_factor(i, near);
    if (navigation_ && crowd_.needs_plan[i]) {  // no route (yet): stand and wait
      next_velocity_[i] = integrate_velocity(a.velocity, steer_towards_velocity(a, Vec2::Zero()),
                                             crowd_.max_force[i], a.max_speed, dt);
      continue;
    }
    Leader leader;
    if (const std::int32_t l = crowd_.leader[i]; l != kNoLeader) {
      const std::size_t li = slot_of_[static_cast<std::size_t>(l)];
      if (crowd_.status[li] != AgentStatus::Arrived && crowd_.deck[li] == a.deck)
        leader = {true, crowd_.position[li], crowd_.velocity[li]};
    }
    const Modulation mod = fx.tipping ? modulation(fx.tipping_model, severity_[i]) : Modulation{};
    const nav::DistanceField* walls = navigation_ ? navigation_->walls(a.deck) : nullptr;
    const Route route{crowd_.path[i], crowd_.path_cursor[i]};

    Vec2 f = Vec2::Zero();
    for (const WeightedBehaviour& b : mind.behaviours) {
      const BehaviourParams& p = b.params;
      switch (b.kind) {
        case BehaviourKind::Seek: f += b.weight * steer_for_seek(a, a.goal); break;
        case BehaviourKind::Flee: f += b.weight * steer_for_flee(a, p.point, p.radius); break;
        case BehaviourKind::Arrive: f += b.weight * steer_for_arrive(a, a.goal, p.radius); break;
        case BehaviourKind::Wander: {
          // The wander angle takes a random walk of p.jitter rad per sqrt(s): uniform steps of
          // unit variance scaled by sqrt(dt), so its spread over a second does not depend on dt.
          SplitMix64 rng(crowd_.rng_state[i]);
          const double step = (2.0 * rng.uniform() - 1.0) * std::sqrt(3.0 * dt) * p.jitter;
          next_rng_state_[i] = rng.state();
          next_wander_angle_[i] = wrap_angle(crowd_.wander_angle[i] + step);
          f += b.weight * mod.wander_weight *
               steer_for_wander(a, next_wander_angle_[i], p.radius * mod.wander_radius, p.distance * mod.wander_distance);
          break;
        }
        case BehaviourKind::Separation:
          f += b.weight * mod.separation_weight * steer_for_separation(a, around, p.radius * mod.separation_radius);
          break;
        case BehaviourKind::Cohesion: f += b.weight * steer_for_cohesion(a, around, p.radius); break;
        case BehaviourKind::Alignment: f += b.weight * steer_for_alignment(a, around, p.radius); break;
        case BehaviourKind::LeaderFollow: f += b.weight * steer_for_leader_follow(a, leader, p.distance, p.angle); break;
        case BehaviourKind::ObstacleAvoidance:
          f += b.weight * mod.avoidance_weight * steer_for_obstacle_avoidance(a, walls, p.distance, p.radius);
          break;
        case BehaviourKind::Containment: f += b.weight * steer_for_containment(a, walls, p.radius); break;
        case BehaviourKind::PathFollowing: f += b.weight * steer_for_path_following(a, route, p.distance, p.radius, walls); break;
        case BehaviourKind::Pursuit: f += b.weight * steer_for_pursuit(a, leader); break;
        case BehaviourKind::Evade: f += b.weight * steer_for_evade(a, leader, p.radius); break;
        case BehaviourKind::OffsetSeek: f += b.weight * steer_for_offset_seek(a, a.goal, p.offset); break;
        case BehaviourKind::OffsetFlee: f += b.weight * steer_for_offset_flee(a, p.point, p.offset, p.radius); break;
        case BehaviourKind::OffsetPursuit: f += b.weight * steer_for_offset_pursuit(a, leader, p.offset, p.radius); break;
        case BehaviourKind::OffsetEvade: f += b.weight * steer_for_offset_evade(a, leader, p.offset, p.radius); break;
        case BehaviourKind::OffsetArrive: f += b.weight * steer_for_offset_arrive(a, a.goal, p.offset, p.radius); break;
        case BehaviourKind::Queue: f += b.weight * steer_for_queue(a, around, p.radius, p.angle); break;
        case BehaviourKind::CollisionAvoidance:
          f += b.weight * steer_for_collision_avoidance(a, around, p.radius, p.distance);
          break;
        case BehaviourKind::Inclination:
          if (fx.inclination) f += b.weight * steer_for_inclination(g_p_, lambda_);
          break;
      }
    }
    next_velocity_[i] = integrate_velocity(a.velocity, f, crowd_.max_force[i], a.max_speed, dt);
  }
}

void Simulation::prepare_body_candidates() {
  // In a tick nobody moves farther than its speed times dt (a push never takes anyone over its
  // top speed): two that touch at the end were within contact + 2 dt v of each other at the
  // start. The reach assumes 1.5 times the fastest top speed (a tilted deck's measured factors
  // go up to 1.5 downhill, TiltedWalking); separate_bodies checks the speeds it gets and looks
  // everyone up if someone was faster. A larger bound would make the reach pass the gathered
  // neighbourhood (a grid cell) at dt 0.1, and every walker look its candidates up.
  double fastest = 0.0;
  for (std::size_t i = 0; i < crowd_.size(); ++i)
    if (on_deck_[i]) fastest = std::max(fastest, crowd_.max_speed[i]);
  body_top_speed_ = fastest;
  body_speed_bound_ = 1.5 * fastest;
  body_reach_ = 2.0 * config_.body_radius + 2.0 * config_.dt * body_speed_bound_;
  body_candidates_.resize(crowd_.size() * kBodyCandidates);
  body_candidate_count_.assign(crowd_.size(), 0);
}

template <typename Visit>
void Simulation::for_each_body_candidate(std::size_t i, Visit&& visit) const {
  const std::uint8_t count = body_candidate_count_[i];
  if (!body_look_up_all_ && count != kBodyLookUp) {
    for (std::size_t k = 0; k < count; ++k) visit(body_candidates_[i * kBodyCandidates + k]);
    return;
  }
  grid_.for_each_within(crowd_.position[i], body_reach_, [&](std::uint32_t j, const Vec2&) {
    if (j != i) visit(j);
  }, crowd_.deck[i]);
}

void Simulation::separate_bodies() {
  // Who walks (and is pushed), once per tick, in one column the passes read by slot.
  const std::size_t n = crowd_.size();
  walks_.resize(n);
  double fastest = body_top_speed_;  // a push never takes anyone over its top speed
  for (std::size_t i = 0; i < n; ++i) {
    walks_[i] = on_deck_[i] && crowd_.status[i] == AgentStatus::Moving && crowd_.role[i] != AgentRole::Avatar;
    if (on_deck_[i]) fastest = std::max(fastest, next_velocity_[i].norm());
  }
  body_look_up_all_ = fastest > body_speed_bound_;
  if (body_look_up_all_) body_reach_ = 2.0 * config_.body_radius + 2.0 * config_.dt * fastest;
  tentative_.resize(n);
  for (int pass = 0; pass < config_.body_passes; ++pass) {
    for (std::size_t i = 0; i < n; ++i) tentative_[i] = crowd_.position[i] + next_velocity_[i] * config_.dt;
    pushed_ = 0;
    pool_.parallel_for(n, [this](std::size_t b, std::size_t e) { keep_bodies_apart(b, e); });
    std::swap(next_velocity_, apart_velocity_);
    if (pushed_ == 0) break;  // nobody touches anybody: the next pass would change nothing
  }
}

void Simulation::keep_bodies_apart(std::size_t begin, std::size_t end) {
  // Every body is where its velocity takes it this tick; a walker whose disc would overlap
  // another's is moved out along the line between the centres: half the overlap if the other
  // walks too (it moves out the other half), all of it if the other stands, waits or is an
  // avatar. Each pass works from the tentative positions the last left, the same for any thread
  // count; where several press at once, a few passes settle what one leaves.
  const double dt = config_.dt;
  const double contact = 2.0 * config_.body_radius;
  std::size_t pushed = 0;
  for (std::size_t i = begin; i < end; ++i) {
    apart_velocity_[i] = next_velocity_[i];
    if (!walks_[i]) continue;
    const Vec2 pi = tentative_[i];
    const std::uint16_t deck = crowd_.deck[i];
    const Vec2 vi = crowd_.velocity[i];
    Vec2 shift = Vec2::Zero();
    for_each_body_candidate(i, [&](std::uint32_t j) {
      const Vec2 away = pi - tentative_[j];
      const double d = away.norm();
      if (d >= contact) return;
      // Coincident centres: apart along x, the lower slot to -x, so that the two go opposite ways.
      Vec2 dir = d > 1e-9 ? Vec2(away / d) : Vec2(i < j ? -1.0 : 1.0, 0.0);
      // Two walking into each other each also step aside to their right, by half the push:
      // pushed straight back, they would stand nose to nose for good (IMO test 8, counterflow).
      if (walks_[j] && vi.dot(crowd_.velocity[j]) < 0.0 && dir.dot(vi) < 0.0)
        dir += 0.5 * Vec2(Vec2(vi.y(), -vi.x()).normalized());  // its right (vi is not zero here)
      shift += dir * ((contact - d) * (walks_[j] ? 0.5 : 1.0));
    });
    if (shift.isZero()) continue;
    Vec2 v = next_velocity_[i] + shift / dt;
    if (const double s = v.norm(); s > crowd_.max_speed[i]) v *= crowd_.max_speed[i] / s;
    // Never out of the deck: a push towards a wall stops at it (the push is dropped).
    const nav::DistanceField* walls = navigation_ ? navigation_->walls(deck) : nullptr;
    if (walls && walls->distance(crowd_.position[i] + v * dt) <= 0.0) continue;
    apart_velocity_[i] = v;
    ++pushed;
  }
  pushed_ += pushed;
}

void Simulation::commit_and_detect_arrivals() {
  const double dt = config_.dt;
  const double t_end = time() + dt;
  for (std::size_t i = 0; i < crowd_.size(); ++i) {
    AgentStatus& st = crowd_.status[i];
    // The ship's motion's share: a hazard zone's slowing is not the motion's (zone factors > 0).
    if (st == AgentStatus::Moving) crowd_.time_slowed[i] += dt * (1.0 - speed_factor_[i] / zone_factor_[i]);
    if (st == AgentStatus::Interrupted) crowd_.time_in_mii[i] += dt;
    crowd_.velocity[i] = next_velocity_[i];
    crowd_.position[i] += next_velocity_[i] * dt;
    crowd_.wander_angle[i] = next_wander_angle_[i];
    crowd_.rng_state[i] = next_rng_state_[i];
    if (!crowd_.path[i].empty()) {
      const Route r{crowd_.path[i], crowd_.path_cursor[i]};
      crowd_.path_cursor[i] = advance_route(r, crowd_.position[i], config_.route_reach);
    }
    if (crowd_.on_stair[i] != kNoStair) {
      walk_stair(i, dt);
      continue;
    }
    const double reach = minds_[crowd_.mind[i]].arrival_radius;
    if (st != AgentStatus::Moving || crowd_.role[i] == AgentRole::Avatar) continue;
    if (crowd_.route_stair[i] != kNoStair && !crowd_.path[i].empty() &&
        (crowd_.path[i].back() - crowd_.position[i]).squaredNorm() <= reach * reach) {
      if (may_step_on_stair(i, t_end)) start_stair(i);  // else it waits at the landing
      continue;
    }
    if (crowd_.deck[i] == crowd_.goal_deck[i] && (crowd_.goal[i] - crowd_.position[i]).squaredNorm() <= reach * reach) {
      st = AgentStatus::Arrived;
      crowd_.arrival_time[i] = t_end;
      crowd_.velocity[i] = Vec2::Zero();
      events_.push_back({tick_, crowd_.id[i], EventKind::Arrived});
    }
  }
}

bool Simulation::may_step_on_stair(std::size_t i, double t) {
  // One person every 1 / (F W) s per stair and direction: the clock advances by that headway from
  // the later of its last value and the start of this tick (t - dt), so a queue enters at exactly
  // the stair's rate. Of several at the landing in one tick, the first in slot order steps on.
  if (!config_.stair_flow_limit) return true;
  const std::int32_t stair = crowd_.route_stair[i];
  const auto walk = navigation_->walk_stair(stair, crowd_.deck[i]);
  if (!walk || !(walk->width > 0.0)) return true;
  const std::size_t k = 2 * static_cast<std::size_t>(stair) + (walk->up ? 1 : 0);
  if (stair_next_entry_.size() <= k) stair_next_entry_.resize(k + 1, -1e300);
  double& next = stair_next_entry_[k];
  if (t < next) return false;
  const double flow = (walk->up ? config_.stair_flow_up : config_.stair_flow_down) * walk->width;
  next = std::max(next, t - config_.dt) + 1.0 / flow;
  return true;
}

void Simulation::start_stair(std::size_t i) {
  const std::int32_t stair = crowd_.route_stair[i];
  crowd_.route_stair[i] = kNoStair;
  crowd_.path[i].clear();
  const auto walk = navigation_->walk_stair(stair, crowd_.deck[i]);
  if (!walk) {  // not a stair from this deck after all: plan again from here
    crowd_.needs_plan[i] = 1;
    return;
  }
  crowd_.on_stair[i] = stair;
  crowd_.stair_progress[i] = 0.0;
  crowd_.position[i] = walk->from;
  crowd_.velocity[i] = Vec2::Zero();
}

void Simulation::walk_stair(std::size_t i, double dt) {
  // Until it steps off, the agent's deck is the one it came from. It walks at its own stair speed
  // (the IMO tables differ up and down), under the same ship-motion factor as on deck.
  const auto walk = navigation_->walk_stair(crowd_.on_stair[i], crowd_.deck[i]);
  if (!walk || crowd_.status[i] != AgentStatus::Moving) return;
  const double speed = (walk->up ? crowd_.stairs_up_speed[i] : crowd_.stairs_down_speed[i]) * speed_factor_[i];
  crowd_.stair_progress[i] += speed * dt;
  const double u = std::min(1.0, crowd_.stair_progress[i] / walk->length);
  crowd_.position[i] = walk->from + (walk->to - walk->from) * u;
  if (u >= 1.0) {
    crowd_.deck[i] = walk->to_deck;
    crowd_.position[i] = walk->to;
    crowd_.on_stair[i] = kNoStair;
    crowd_.needs_plan[i] = 1;
    next_plan_time_[i] = 0.0;
  }
}

}  // namespace velos::crowd
