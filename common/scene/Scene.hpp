#pragma once
/// A scene as loaded and validated: everything a run needs, in SI units. The file format is
/// documented in docs/scene-format.md.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <optional>

#include "common/analysis/ImoSimplified.hpp"
#include "common/crowd/Mind.hpp"
#include "common/crowd/MotionEffects.hpp"
#include "common/hazard/HazardTimeline.hpp"
#include "common/math/PiecewiseLinear.hpp"
#include "common/math/Vec.hpp"
#include "common/nav/DeckMesh.hpp"
#include "common/nav/NavMesh.hpp"
#include "common/nav/Polygon.hpp"
#include "common/nav/Topology.hpp"
#include "common/ship/WaveSpectrum.hpp"

namespace velos::scene {

/// Where in the scene file something was written (1-based; 0 if unknown), for later errors.
struct Where {
  int line{0}, column{0};
};

struct DeckSpec {
  std::uint16_t id{0};
  std::string name;
  std::filesystem::path mesh;  ///< resolved against the scene file's folder
  double z{0.0};               ///< m: height of the deck's floor above P (ship frame, as in the mesh)
  Where where;
};

struct GeometrySpec {
  double scale{1.0};  ///< mesh units to m
  nav::UpAxis up{nav::UpAxis::Z};
  nav::NavMeshParams navmesh;
  double wall_field_resolution{0.1};  ///< m
  /// m: walls drawn to this height where a deck's mesh is a floor plan (no wall of its own).
  double wall_height{2.5};
  std::vector<DeckSpec> decks;
};

/// A camera the scene declares for pictures and videos (velos-capture --camera NAME).
struct CameraSpec {
  std::string name;
  Vec3 position{Vec3::Zero()};  ///< m, in the frame below
  Vec3 target{Vec3::Zero()};    ///< m, where it looks
  double fov_deg{50.0};         ///< vertical field of view
  bool ship_fixed{false};       ///< true: moves with the ship (the horizon tilts); false: world-fixed
  Where where;
};

struct NamedPoint {
  std::uint16_t deck{0};
  Vec2 at{Vec2::Zero()};  ///< m
  Where where;
};

/// How long after the alarm an agent starts to move.
struct ResponseSpec {
  enum class Kind { None, Fixed, Uniform, Distribution } kind{Kind::None};
  double a{0.0}, b{0.0};      ///< s: the fixed time, or the uniform range
  std::string distribution;   ///< an id of the demographics' response times (e.g. "day")
};

struct Population {
  std::string name;
  int count{0};
  std::string start;      ///< a point (agents within `spread` of it) or an area (anywhere in it)
  double spread{1.0};     ///< m
  std::string target;     ///< a point, or an area (its centroid)
  /// Points or areas to go to instead when a hazard cuts every route to `target`: the nearest
  /// one still reachable (by route length).
  std::vector<std::string> fallback_targets;
  bool demographics{true};      ///< speeds from the demographics table; else `speed`
  double speed_min{1.2}, speed_max{1.2};  ///< m/s, flat floor, when not from the table
  double max_force{3.0};  ///< m/s^2
  ResponseSpec response;
  int family_size{1};     ///< > 1: families of this size follow their first member
  int crew{0};            ///< crew members who lead this population to its target
  std::string mind{"default"};
  Where where, target_where;
};

/// A box or a convex polygon on a deck whose state a hazard time table sets (docs/hazards.md). It
/// is baked into the navigation mesh as a door (so it can close without a rebuild), and also
/// listed in topology.doors, open.
struct HazardZone {
  std::string name;
  std::uint16_t deck{0};
  Vec2 min{Vec2::Zero()}, max{Vec2::Zero()};  ///< m, ship frame; a polygon's bounds
  std::vector<Vec2> outline;  ///< a convex polygon, counter-clockwise (m); empty: the box
  /// Whether `p` (on the zone's deck) is inside it (a box's edges included; a polygon's either way).
  [[nodiscard]] bool contains(const Vec2& p) const;
  /// Whether segment a-b (on the zone's deck) meets it.
  [[nodiscard]] bool meets(const Vec2& a, const Vec2& b) const;
};

inline bool HazardZone::contains(const Vec2& p) const {
  if (!(p.array() >= min.array()).all() || !(p.array() <= max.array()).all()) return false;
  return outline.empty() || nav::polygon_contains(outline, p);
}

inline bool HazardZone::meets(const Vec2& a, const Vec2& b) const {
  return outline.empty() ? nav::segment_meets_box(a, b, min, max) : nav::segment_meets_polygon(outline, a, b);
}
struct HazardSpec {
  std::vector<HazardZone> zones;
  std::filesystem::path timeline;  ///< the time table, resolved; empty: the zones stay passable
  std::vector<hazard::ZoneChange> changes;  ///< the time table's rows, by time
  /// m: nobody enters a zone whose visibility is below this while another way or a fallback target
  /// is clear of it (docs/hazards.md); 0: smoke never turns anyone away.
  double avoid_visibility_m{3.0};
  /// A flooding's mean heel and trim (rad, against s from the start of the run), from the CSV
  /// `t,heel_deg,trim_deg`: added to the ship's motion (ship::MeanInclination). Empty: none.
  std::filesystem::path flooding;
  PiecewiseLinear heel, trim;
  Where where;
};
enum class MotionSourceKind { None, History, Rao, Accelerometer };

struct MotionSpec {
  MotionSourceKind source{MotionSourceKind::None};
  std::filesystem::path file;  ///< history or accelerometer record; or the RAO table
  double ulen{1.0};            ///< WAMIT length scale for .4 RAO files, m
  ship::SpectrumParams spectrum;
  double heading_deg{90.0};
  int components{400};
  double record_duration{3 * 3600.0};  ///< s: the sea-state record synthesised once per case
  std::uint64_t sea_seed{1};
  double smoothing{0.0};               ///< s, motion histories
  Vec3 sensor{Vec3::Zero()};           ///< accelerometer position, m
  bool random_start{true};             ///< each run starts at a random time of the record
  crowd::MotionEffects effects;
};

struct Scene {
  std::string file;  ///< the YAML file it was read from
  std::string name;
  std::string description;
  std::string case_name;                ///< the case applied, empty if none
  std::vector<std::string> case_names;  ///< every case the file defines
  double dt{0.05};            ///< s
  double duration{300.0};     ///< s: the run stops then even if not everyone has arrived
  std::uint64_t seed{1};
  double sample_interval{0.5};  ///< s between trajectory samples and density samples
  double body_radius{0.2};      ///< m: people are discs that do not overlap; 0: only soft separation
  bool speed_density{true};     ///< slower in a crowd (the IMO corridor speed-density table)
  bool stair_flow{true};        ///< stairs admit at most their IMO maximum flow (0.88 / 1.1 p/(m s) up / down)
  GeometrySpec geometry;
  nav::Topology topology;
  std::map<std::string, NamedPoint> points;
  std::filesystem::path demographics;   ///< the demographics table, resolved
  std::filesystem::path tilted_walking; ///< the walking-on-tilted-decks data, resolved (loaded into motion.effects)
  std::map<std::string, crowd::Mind> minds;
  std::vector<Population> populations;
  MotionSpec motion;
  std::vector<CameraSpec> cameras;
  HazardSpec hazards;
  /// The escape route described for the IMO simplified method, if the scene gives one.
  std::optional<analysis::SimplifiedInput> imo_simplified;
};

}  // namespace velos::scene
