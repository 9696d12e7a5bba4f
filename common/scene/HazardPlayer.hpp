#pragma once
/// Plays a scene's hazard time table on one run (docs/hazards.md): at each row's time the zone
/// takes its state. An impassable zone is closed like a door (routes avoid it, its outline is a
/// wall) and everyone replans; whoever then has no route to their target is sent to the nearest
/// reachable of their population's fallback targets (event Rerouted), or is cut off (CutOff). A
/// slowed zone multiplies the speed limit of the walkers inside it by its speed factor, by the
/// smoke law at its visibility and by the wading law at its water depth. A zone whose visibility is below the scene's avoid_visibility_m is
/// avoided: routes go round it while they can, and whoever's route must cross it (not already
/// inside) goes to a fallback target whose route does not, if one has (event Rerouted).
#include <cstdint>
#include <string>
#include <vector>

#include "common/crowd/Simulation.hpp"
#include "common/hazard/HazardTimeline.hpp"
#include "common/hazard/SmokeSpeed.hpp"
#include "common/hazard/WadingSpeed.hpp"
#include "common/nav/DeckNavigation.hpp"
#include "common/scene/Scene.hpp"

namespace velos::scene {

/// What one row of the time table did, when it was applied.
struct HazardRecord {
  double t{0.0};  ///< s: the simulation time it took effect
  std::string zone;
  hazard::ZoneState state{hazard::ZoneState::Passable};
  double speed_factor{1.0};  ///< what walkers inside get (speed factor x smoke), 0 if impassable
  bool avoided{false};       ///< slowed by smoke thinner than avoid_visibility_m: routes go round it
  bool from_timeline{true};  ///< a row of the scene's time table; else a live input (set())
  std::size_t inside{0};     ///< people inside the zone then (not arrived)
  std::size_t rerouted{0}, cut_off{0};
};

class HazardPlayer {
 public:
  /// `navigation` holds the zones as doors; they are all opened now (a world's navigation is
  /// shared by the runs of a thread one after the other). `group_names` by agent id, as the run's.
  HazardPlayer(const Scene& scene, nav::DeckNavigation* navigation, const std::vector<std::string>& group_names);

  /// Applies the rows due by sim.time() and reroutes who must be (their events come with the next
  /// step). Call it before each step (Run::step).
  void advance(crowd::Simulation& sim);
  /// Why `change` cannot be applied (an unknown zone, a value out of range, as the time table's
  /// reader refuses them), or empty.
  [[nodiscard]] std::string check(const hazard::ZoneChange& change) const;
  /// Applies `change` at the next advance(), before the rows of the time table then due (a live
  /// session's hazard input). check() it first.
  void set(const hazard::ZoneChange& change) { live_.push_back(change); }
  /// The navigation was replaced (a live session's blocked area): the zones' doors are in it, and
  /// are set to the zones' states (closed, avoided) again.
  void set_navigation(nav::DeckNavigation* navigation);

  [[nodiscard]] const std::vector<HazardRecord>& log() const { return log_; }
  [[nodiscard]] hazard::ZoneState state(const std::string& zone) const;

 private:
  struct Target {
    std::uint16_t deck{0};
    Vec2 at{Vec2::Zero()};
  };
  void reroute(crowd::Simulation& sim, HazardRecord* record);
  [[nodiscard]] double zone_factor(const hazard::ZoneChange& c) const;
  [[nodiscard]] bool avoided(const hazard::ZoneChange& c) const;
  /// Whether `leg` passes through an avoided zone on `deck`.
  [[nodiscard]] bool crosses_avoided(std::uint16_t deck, const std::vector<Vec2>& leg) const;
  [[nodiscard]] bool inside_avoided(std::uint16_t deck, const Vec2& p) const;

  nav::DeckNavigation* navigation_;
  std::vector<HazardZone> zones_;
  std::vector<hazard::ZoneChange> changes_;
  std::vector<hazard::ZoneChange> live_;  ///< set() since the last advance()
  std::size_t next_{0};
  std::vector<hazard::ZoneChange> current_;        ///< by zone: its last row (Passable if none yet)
  std::vector<std::vector<Target>> fallbacks_;     ///< by agent id
  std::vector<std::uint8_t> check_;                ///< by agent id: see whether it still has a route
  hazard::SmokeSpeedLaw smoke_;
  hazard::WadingSpeedLaw wading_;
  double avoid_visibility_m_;
  std::vector<HazardRecord> log_;
};

}  // namespace velos::scene
