#pragma once
/// One navigation mesh per deck, built with Recast and queried with Detour.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/math/Vec.hpp"
#include "common/nav/DeckMesh.hpp"

class dtQueryFilter;

class dtNavMesh;

namespace velos::nav {

/// How the deck is voxelised and which agent the mesh is cut for. Finer cells follow the walls
/// more closely but cost build time and memory roughly as 1/cell_size^2.
struct NavMeshParams {
  double cell_size{0.1};       ///< m, horizontal voxel size. Must be positive.
  double cell_height{0.05};    ///< m, vertical voxel size. Must be positive.
  double agent_radius{0.25};   ///< m; the mesh keeps this far (rounded up to cells) from walls.
  double agent_height{2.0};    ///< m, headroom an agent needs. Must be positive.
  double max_climb{0.3};       ///< m, highest step an agent walks up or down (sills, stairs).
  double max_slope_deg{30.0};  ///< deg, steepest walkable floor; steeper triangles are walls.
};

/// A door on the deck plane: an axis-aligned box in ship x, y (m), or a convex polygon inside it,
/// over the full height. The mesh is split at its boundary so that the door's polygons can be
/// closed and opened.
struct DoorZone {
  std::string name;  ///< unique within a mesh
  Vec2 min, max;     ///< m, ship frame; min <= max componentwise; a polygon's bounds
  std::vector<Vec2> outline;  ///< a convex polygon (m, 3 or more vertices); empty: the box
};

/// A Detour navigation mesh of one deck, in the ship frame (x forward, y to port, z up; Recast
/// works y-up internally). Move-only; owns its dtNavMesh and dtNavMeshQuery.
///
/// Not thread-safe: queries are const but share one mutable Detour query object, so use one
/// NavMesh per thread (they are cheap to load from the cache). Results are deterministic.
class NavMesh {
 public:
  /// Builds the mesh of `deck`: triangles no steeper than max_slope_deg are floor, steeper ones
  /// (walls, bulkheads) cut it. Each door's area is marked so polygons split at its boundary.
  /// @throws std::invalid_argument on bad parameters, triangle indices, or duplicate door names.
  /// @throws std::runtime_error if Recast or Detour fail or nothing is walkable.
  static NavMesh build(const TriangleMesh& deck, const NavMeshParams& params,
                       std::span<const DoorZone> doors);

  /// A moved-from NavMesh may only be assigned to or destroyed.
  NavMesh(NavMesh&&) noexcept;
  NavMesh& operator=(NavMesh&&) noexcept;
  NavMesh(const NavMesh&) = delete;
  NavMesh& operator=(const NavMesh&) = delete;
  ~NavMesh();

  /// Corners of the shortest walkable path from `from` to `to` (m, ship frame), both ends
  /// included: the first corner is `from` and the last `to`, each snapped onto the mesh (a point
  /// counts as on the mesh within query_half_extents() of it; z of the corners is the mesh
  /// surface, up to cell_height above the floor). std::nullopt when either end is off the mesh
  /// (or only near closed doors' polygons) or `to` is unreachable (for instance behind a closed
  /// door). Cost: about 2-5 us for a few metres, 60-90 us bow to stern of a 160 m cabin deck.
  /// Avoided doors (set_door_avoided) are left out while another path exists, unless `from` or
  /// `to` is in one.
  std::optional<std::vector<Vec3>> find_path(const Vec3& from, const Vec3& to) const;

  /// Opens or closes a door: a closed door's polygons are excluded from planning, so paths go
  /// round it or fail. All doors start open. @throws std::invalid_argument for an unknown name.
  void set_door_open(const std::string& name, bool open);
  /// @throws std::invalid_argument for an unknown name.
  bool door_open(const std::string& name) const;
  /// Marks a door's polygons to be avoided (a smoky zone): find_path goes round them when it can.
  /// @throws std::invalid_argument for an unknown name.
  void set_door_avoided(const std::string& name, bool avoided);
  /// The doors the mesh was built with, in build order.
  std::vector<DoorZone> doors() const;

  /// True if the mesh (every polygon, open or closed doors alike) is within `tolerance` (m,
  /// horizontally) of `p` and within max_climb + cell_height of it vertically.
  bool on_mesh(const Vec3& p, double tolerance) const;

  /// The mesh's polygons projected on the deck plane (ship x, y; m), counter-clockwise, closed
  /// doors included. Their union is where an agent's centre may stand.
  std::vector<std::vector<Vec2>> walkable_polygons() const;

  /// Number of polygons in the mesh.
  int polygon_count() const;
  const NavMeshParams& params() const;
  /// Half-size (m, ship x, y, z) of the box in which find_path looks for the mesh around its
  /// ends: max(0.5, 2 agent_radius) horizontally, agent_height / 2 vertically.
  Vec3 query_half_extents() const;
  /// The Detour mesh itself, for code that drives Detour directly (the benchmark beside
  /// DetourCrowd). Recast's frame: y up, (x, z) = (ship x, -ship y).
  dtNavMesh* detour_mesh() const;

  /// Writes the mesh (not the doors' open state) to `file` atomically: to a temporary file
  /// beside it, then renamed. @throws std::runtime_error on I/O failure.
  void save(const std::filesystem::path& file) const;
  /// Reads a mesh saved by save(). std::nullopt if the file is missing, truncated, corrupt, from
  /// another format version, or was built from other inputs than `expected_key` says. All doors
  /// start open.
  static std::optional<NavMesh> load(const std::filesystem::path& file, std::uint64_t expected_key);
  /// A 64-bit hash (FNV-1a, stable across runs and machines of the same endianness) of every
  /// input of build() and of the cache format version.
  static std::uint64_t cache_key(const TriangleMesh& deck, const NavMeshParams& params,
                                 std::span<const DoorZone> doors);

 private:
  struct Impl;
  explicit NavMesh(std::unique_ptr<Impl> impl);
  std::optional<std::vector<Vec3>> find_path_with(const dtQueryFilter& filter, const Vec3& from, const Vec3& to) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace velos::nav
