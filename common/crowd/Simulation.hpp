#pragma once
/// The one step function every host uses (velos-sim, velos-server): a fixed-dt tick over the
/// crowd, under the ship's motion.
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "common/crowd/Crowd.hpp"
#include "common/crowd/Mind.hpp"
#include "common/crowd/MotionEffects.hpp"
#include "common/crowd/Navigation.hpp"
#include "common/crowd/NeighbourGrid.hpp"
#include "common/crowd/behaviours/Steering.hpp"
#include "common/crowd/SpeedDensity.hpp"
#include "common/crowd/WorkerPool.hpp"
#include "common/ship/AccelerationWindow.hpp"
#include "common/ship/MotionSource.hpp"
#include "common/ship/PointBatch.hpp"

namespace velos::crowd {

struct SimulationConfig {
  double dt{0.05};                ///< s, positive; the IMO advanced method asks for at most 1 s
  unsigned threads{1};            ///< results are bit-identical for any count
  MotionEffects effects;          ///< none by default
  std::map<std::uint16_t, double> deck_height;  ///< m of each deck above P (z of the feet); 0 if absent
  double route_reach{0.6};        ///< m: a route corner this close counts as passed
  double replan_interval{1.0};    ///< s between tries for an agent that has no route
  /// A walker that moved less than `stuck_distance` m over the last `stuck_interval` s with nobody
  /// within `stuck_alone_radius` m of it plans its route again from where it is (pushed off its
  /// route behind a door's jamb, it would otherwise press on the wall for good). One held up by
  /// others is waiting, not lost: it keeps its route. 0: never.
  double stuck_interval{5.0};
  double stuck_distance{0.2};
  double stuck_alone_radius{1.0};
  double crew_wait_distance{3.0}; ///< m: a guiding crew member slows when a follower is farther, stops at twice it
  bool alarm_at_start{true};      ///< else agents wait for sound_alarm()
  /// m: people are discs of this radius that do not overlap (a walker whose step would enter
  /// another's body is moved out of it, docs/model.md); 0 leaves only the soft Separation.
  double body_radius{0.0};
  int body_passes{3};             ///< passes of the non-overlap correction per tick
  /// Slower in a crowd (off by default in the core; scenes turn it on, docs/model.md).
  SpeedDensity speed_density;
  /// At most this many persons per second and metre of clear width step onto a stair (the IMO
  /// simplified method's maximum specific flows, MSC.1/Circ.1533 annex 2: 0.88 up, 1.1 down); the
  /// others wait at its landing. Off by default in the core; scenes turn it on (docs/model.md).
  bool stair_flow_limit{false};
  double stair_flow_up{0.88};    ///< p/(m s)
  double stair_flow_down{1.1};   ///< p/(m s)
  /// Every so many ticks the agents' slots are reordered by position (neighbour-grid cell order),
  /// so that neighbours on deck are neighbours in memory; 0 never. Only for crowds of at least
  /// `reorder_min_agents`: smaller ones fit in the cache anyway.
  std::uint32_t reorder_interval{50};
  std::size_t reorder_min_agents{2048};
  /// s: an avatar that left gives its id and slot to the next avatar added at least this long
  /// after, so that the crowd does not grow with every join of a long session; negative: never.
  double avatar_reuse_after{10.0};
};

/// Rerouted: sent to another target because a hazard cut the route to its own (scene::HazardPlayer);
/// CutOff: a hazard left it no reachable target.
enum class EventKind : std::uint8_t { Started, Arrived, MiiStarted, MiiEnded, NoRoute, Rerouted, CutOff };

/// A box on a deck where walkers go slower (a hazard: smoke, a slowed passage): their speed limit
/// is multiplied by `factor` after the ship's motion effects.
struct SpeedZone {
  std::uint16_t deck{0};
  Vec2 min{Vec2::Zero()}, max{Vec2::Zero()};  ///< m, ship frame; a polygon's bounds
  double factor{1.0};                         ///< (0, 1]
  std::vector<Vec2> outline;                  ///< a polygon inside the box (m); empty: the box
};

/// What moves an avatar: a desired velocity (m/s), or a target it walks straight to (m).
struct AvatarCommand {
  enum class Mode : std::uint8_t { Velocity, Target } mode{Mode::Velocity};
  Vec2 value{Vec2::Zero()};
};
struct Event {
  std::uint64_t tick;
  std::uint32_t agent;  ///< id
  EventKind kind;
};

class Simulation {
 public:
  /// `minds[crowd.mind[i]]` is agent i's mind. `motion` is shared and read-only; `navigation`
  /// may be null (open decks: straight routes, no walls) and must outlive the simulation.
  Simulation(Crowd crowd, std::vector<Mind> minds, std::shared_ptr<const ship::MotionSource> motion,
             SimulationConfig config, const Navigation* navigation = nullptr);

  /// Advances one tick: the phases below, in this order. Every agent is computed from the
  /// frozen state of the previous tick, then all are committed.
  void step();

  /// Starts the evacuation: waiting agents begin their response time at this tick.
  void sound_alarm();
  /// The geometry changed (a door opened or closed): every agent replans at the next tick.
  void topology_changed();
  /// Sends agents `ids` (those not arrived) to `goal` on `deck`: they replan at the next tick.
  void redirect(std::span<const std::uint32_t> ids, std::uint16_t deck, const Vec2& goal);
  /// New geometry (an area blocked or unblocked): it must outlive the simulation, as the first.
  /// Every agent replans at the next tick.
  void set_navigation(const Navigation* navigation);
  /// The ship's motion from now on (a new sea state or heading), read from the current time.
  void set_motion(std::shared_ptr<const ship::MotionSource> motion);
  /// The zones that slow walkers from the next tick on (replacing the last set). Throws
  /// std::invalid_argument for a factor outside (0, 1].
  void set_speed_zones(std::vector<SpeedZone> zones);
  /// An event about agent `id` that a layer above the step decided between ticks: it is among
  /// the events of the next step, with that step's tick.
  void record_event(std::uint32_t id, EventKind kind) { pending_events_.push_back({tick_, id, kind}); }

  /// Adds an avatar (spec.role is set to Avatar) standing at spec.position on spec.deck; returns
  /// its id. It moves only by set_avatar_command(), at most at spec.max_speed, and never into a
  /// wall; no MII stops it and it never arrives. Throws std::invalid_argument for a deck the
  /// simulation does not know. It takes the id and slot of the avatar that left first, at least
  /// config.avatar_reuse_after ago (the lowest such id), if there is one; else a new one.
  std::uint32_t add_avatar(AgentSpec spec);
  /// Slots avatars hold in the crowd: present, or left and not yet given to another.
  [[nodiscard]] std::size_t avatar_slots() const { return avatars_; }
  /// add_avatar() would reuse a departed avatar's slot rather than grow the crowd.
  [[nodiscard]] bool has_reusable_avatar_slot() const { return reusable_avatar().has_value(); }
  /// Throws std::invalid_argument unless `id` is an avatar still present.
  void set_avatar_command(std::uint32_t id, const AvatarCommand& command);
  /// The avatar leaves: it stops being an obstacle (status Removed).
  void remove_avatar(std::uint32_t id);
  [[nodiscard]] bool is_present_avatar(std::uint32_t id) const;
  /// The tick agent `id` was removed at (an avatar that left), or none.
  [[nodiscard]] std::optional<std::uint64_t> removed_at(std::uint32_t id) const;

  [[nodiscard]] std::uint64_t tick() const { return tick_; }
  [[nodiscard]] double time() const { return static_cast<double>(tick_) * config_.dt; }
  [[nodiscard]] double dt() const { return config_.dt; }
  [[nodiscard]] const SimulationConfig& config() const { return config_; }
  /// The agents by slot (see Crowd: `crowd().id[slot]` is the agent's id).
  [[nodiscard]] const Crowd& crowd() const { return crowd_; }
  /// The slot of agent `id`.
  [[nodiscard]] std::size_t slot_of(std::uint32_t id) const { return slot_of_[id]; }
  [[nodiscard]] const ship::ShipState& ship() const { return ship_; }
  /// Every agent that is not an avatar has arrived.
  [[nodiscard]] bool all_arrived() const { return crowd_.arrived_count() + avatars_ == crowd_.size(); }
  /// Agents that are not avatars (present or gone).
  [[nodiscard]] std::size_t scene_agents() const { return crowd_.size() - avatars_; }
  /// Events of the last tick.
  [[nodiscard]] const std::vector<Event>& events() const { return events_; }
  /// Per slot, for the last tick: the factor on max_velocity from the ship's motion and the speed
  /// zones (0..1).
  [[nodiscard]] const std::vector<double>& speed_factors() const { return speed_factor_; }
  /// Per slot, for the last tick: the speed zones' share of speed_factors() (1 outside every zone),
  /// so that time lost to the ship's motion and time lost to hazards are told apart.
  [[nodiscard]] const std::vector<double>& zone_factors() const { return zone_factor_; }

 private:
  [[nodiscard]] std::optional<std::uint32_t> reusable_avatar() const;
  void reorder_for_locality();
  void sample_ship_motion();
  void start_agents();
  void replan_stuck();
  /// Nobody else within stuck_alone_radius of agent i on its deck (in the last tick's grid).
  [[nodiscard]] bool alone(std::size_t i) const;
  void plan_routes();
  void rebuild_neighbours();
  void apply_ship_motion_effects();
  void apply_speed_zones();
  void guide_groups();
  void compute_next_velocities(std::size_t begin, std::size_t end);
  void keep_bodies_apart(std::size_t begin, std::size_t end);
  void prepare_body_candidates();
  /// Walker i's body candidates, from its neighbours within `gathered_radius` (compute_next_velocities).
  void note_body_candidates(std::size_t i, std::span<const Nearby> near, double gathered_radius);
  void separate_bodies();
  /// keep_bodies_apart's candidate j for walker i, those near enough to touch it this tick: in
  /// the grid's order, whether from its list or from the grid.
  template <typename Visit>
  void for_each_body_candidate(std::size_t i, Visit&& visit) const;
  void commit_and_detect_arrivals();
  void start_stair(std::size_t slot);
  void walk_stair(std::size_t slot, double dt);
  [[nodiscard]] bool may_step_on_stair(std::size_t slot, double t);
  [[nodiscard]] Vec2 avatar_velocity(std::size_t slot) const;
  /// `near`: the others within the grid's cell size of it (gather_near).
  [[nodiscard]] double density_factor(std::size_t slot, std::span<const Nearby> near) const;
  void resize_scratch();
  void fill_motion_window();
  void update_corners();
  [[nodiscard]] Vec2 next_corner(std::size_t slot) const;
  /// The inclination case with the measured walking factors keeps the trailing accelerations.
  [[nodiscard]] bool uses_motion_window() const { return config_.effects.inclination && config_.effects.inclination_model.walking; }
  void walking_speed_factors(const TiltedWalking& w, double phi);

  Crowd crowd_;
  std::vector<Mind> minds_;
  std::shared_ptr<const ship::MotionSource> motion_;
  SimulationConfig config_;
  const Navigation* navigation_;
  WorkerPool pool_;
  std::uint64_t tick_{0};
  double alarm_time_{-1.0};
  ship::ShipState ship_;
  NeighbourGrid grid_;
  double density_radius_;    // m: speed_density.radius, at most a grid cell (one query of 3x3 cells)
  std::vector<Event> events_, pending_events_;
  std::vector<SpeedZone> speed_zones_;
  // Per-tick scratch, one slot per agent.
  std::vector<std::uint8_t> on_deck_;
  std::vector<double> speed_factor_, severity_, guide_factor_;
  std::vector<double> zone_factor_;
  bool zone_factors_set_{false};  // zone_factor_ holds a value other than 1
  std::vector<double> deck_z_;  // by deck id
  std::vector<double> next_plan_time_;
  std::vector<Vec2> corner_;  // each one's next route corner this tick (its position if none)
  std::vector<std::uint8_t> facing_sector_;  // facing_sector of the way to it
  bool looks_at_corners_{false};             // a mind has Collision Avoidance: keep the two above
  std::vector<double> stair_next_entry_;  // s, by 2 x stair + up: when the next person may step on
  std::vector<Vec2> next_velocity_;
  std::vector<Vec2> apart_velocity_;  // next_velocity_ after keep_bodies_apart
  std::vector<Vec2> tentative_;       // where next_velocity_ takes each, for keep_bodies_apart
  std::vector<std::uint8_t> walks_;   // moving on deck, not an avatar: pushed by keep_bodies_apart
  // keep_bodies_apart's candidates: each walker's neighbours near enough at the start of the tick
  // to touch it by its end (within body_reach_, taken from its gathered neighbours), up to
  // kBodyCandidates a walker; more, or a reach beyond the gathering: kBodyLookUp, the grid.
  static constexpr std::size_t kBodyCandidates = 8;
  static constexpr std::uint8_t kBodyLookUp = 0xff;
  std::vector<std::uint32_t> body_candidates_;       // kBodyCandidates per slot
  std::vector<std::uint8_t> body_candidate_count_;   // per slot
  double body_reach_{0.0};        // m: contact + 2 dt body_speed_bound_
  double body_top_speed_{0.0};    // m/s: the fastest top speed on deck this tick
  double body_speed_bound_{0.0};  // m/s: what the reach assumes of anyone's speed this tick
  bool body_look_up_all_{false};  // someone was faster: every walker looks its candidates up
  std::atomic<std::size_t> pushed_{0};
  std::vector<double> next_wander_angle_;
  std::vector<std::uint64_t> next_rng_state_;
  std::vector<std::vector<std::uint32_t>> followers_;  // by id, of ids
  std::vector<std::uint32_t> slot_of_;                 // by id
  std::vector<Vec2> stuck_check_;                      // by id: where it was at the last check (NaN: not walking)
  std::vector<AvatarCommand> avatar_command_;          // by id (unused for the others)
  std::map<std::uint32_t, std::uint64_t> removed_at_;  // avatar id -> the tick it left at
  std::size_t avatars_{0};                             // slots held by avatars
  ship::PointBatch points_;
  ship::PointBatchResult tipping_;
  // Inclination, the same for everyone on board at this tick.
  Vec2 g_p_{Vec2::Zero()};
  double lambda_{0.0};
  bool too_steep_{false};
  ship::AccelerationWindow motion_window_;  // trailing accelerations, for the dynamic walking factor
};

}  // namespace velos::crowd
