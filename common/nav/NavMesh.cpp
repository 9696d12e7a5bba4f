#include "common/nav/NavMesh.hpp"

#include <DetourAlloc.h>
#include <DetourNavMesh.h>
#include <DetourNavMeshBuilder.h>
#include <DetourNavMeshQuery.h>
#include <DetourStatus.h>
#include <Recast.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "common/nav/Polygon.hpp"

namespace velos::nav {

namespace {

// Polygon flags. Every polygon is either plain floor or part of a door; a closed door's
// polygons also carry kClosed, which the query filter excludes; an avoided one's kAvoid, which
// routes leave out while they can.
constexpr unsigned short kWalk = 0x1;
constexpr unsigned short kDoor = 0x2;
constexpr unsigned short kClosed = 0x4;
constexpr unsigned short kAvoid = 0x8;

// Recast area ids: 63 is plain walkable floor; doors take 1..62 by build order (cycling when a
// deck has more doors, which only matters if two doors with the same id touch).
constexpr int kDoorAreaCount = RC_WALKABLE_AREA - 1;
unsigned char door_area(std::size_t index) {
  return static_cast<unsigned char>(1 + index % kDoorAreaCount);
}

constexpr int kVertsPerPoly = 6;  // Detour's maximum (DT_VERTS_PER_POLYGON)
// Cache file layout version; part of the cache key, so bumping it invalidates old caches.
constexpr std::uint32_t kFormatVersion = 2;  // 2: doors carry their outline
constexpr std::array<char, 8> kMagic{'V', 'E', 'L', 'O', 'S', 'N', 'A', 'V'};
constexpr std::uint32_t kByteOrderMark = 0x01020304;

// Ship (x fwd, y port, z up) <-> Recast (y up): (x, y, z) -> (x, z, -y), a proper rotation.
std::array<float, 3> to_recast(const Vec3& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.z()), static_cast<float>(-p.y())};
}
Vec3 from_recast(const float* p) { return {p[0], -static_cast<double>(p[2]), p[1]}; }

struct NavMeshDeleter {
  void operator()(dtNavMesh* m) const { dtFreeNavMesh(m); }
};
struct QueryDeleter {
  void operator()(dtNavMeshQuery* q) const { dtFreeNavMeshQuery(q); }
};
struct HeightfieldDeleter {
  void operator()(rcHeightfield* p) const { rcFreeHeightField(p); }
};
struct CompactDeleter {
  void operator()(rcCompactHeightfield* p) const { rcFreeCompactHeightfield(p); }
};
struct ContourDeleter {
  void operator()(rcContourSet* p) const { rcFreeContourSet(p); }
};
struct PolyMeshDeleter {
  void operator()(rcPolyMesh* p) const { rcFreePolyMesh(p); }
};
struct DetailDeleter {
  void operator()(rcPolyMeshDetail* p) const { rcFreePolyMeshDetail(p); }
};

// FNV-1a, 64 bit: simple, stable across runs, good enough to tell inputs apart.
class Fnv1a {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001b3ULL;
    }
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_{0xcbf29ce484222325ULL};
};

void check_params(const NavMeshParams& p) {
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(p.cell_size) || !positive(p.cell_height) || !positive(p.agent_height))
    throw std::invalid_argument(
        "NavMeshParams: cell_size, cell_height and agent_height must be "
        "positive");
  if (!(p.agent_radius >= 0.0) || !std::isfinite(p.agent_radius) || !(p.max_climb >= 0.0) ||
      !std::isfinite(p.max_climb))
    throw std::invalid_argument("NavMeshParams: agent_radius and max_climb must be >= 0");
  if (!(p.max_slope_deg > 0.0 && p.max_slope_deg < 90.0))
    throw std::invalid_argument("NavMeshParams: max_slope_deg must be in (0, 90)");
}

void check_doors(std::span<const DoorZone> doors) {
  for (std::size_t i = 0; i < doors.size(); ++i) {
    const DoorZone& d = doors[i];
    if (!(d.min.array() <= d.max.array()).all() || !d.min.allFinite() || !d.max.allFinite())
      throw std::invalid_argument("door '" + d.name + "': min must be <= max and finite");
    if (!d.outline.empty() && !polygon_convex(d.outline))
      throw std::invalid_argument("door '" + d.name + "': its outline must be a convex polygon of 3 or more vertices");
    for (std::size_t j = 0; j < i; ++j)
      if (doors[j].name == d.name) throw std::invalid_argument("duplicate door '" + d.name + "'");
  }
}

// Distance (m) from `p` to the box of `door` on the deck plane; 0 inside.
double box_distance(const DoorZone& door, const Vec2& p) {
  const Vec2 d = (door.min - p).cwiseMax(p - door.max).cwiseMax(Vec2::Zero());
  return d.norm();
}

}  // namespace

struct NavMesh::Impl {
  struct Door {
    DoorZone zone;
    std::vector<dtPolyRef> polys;
    bool open{true};
    bool avoided{false};
    [[nodiscard]] unsigned short flags() const {
      return static_cast<unsigned short>(kDoor | (open ? 0 : kClosed) | (avoided ? kAvoid : 0));
    }
  };

  NavMeshParams params;
  std::uint64_t key{0};  // cache_key() of the inputs this mesh was built from
  std::vector<Door> doors;
  std::unique_ptr<dtNavMesh, NavMeshDeleter> mesh;
  std::unique_ptr<dtNavMeshQuery, QueryDeleter> query;
  dtQueryFilter filter;      // plans around closed doors
  dtQueryFilter any_filter;  // geometry only, for on_mesh
  dtQueryFilter avoid_filter;  // plans around closed and avoided doors
  int avoided{0};              // doors avoided now
  int polys{0};
  // Scratch buffers for find_path, sized once (a path visits each polygon at most once).
  std::vector<dtPolyRef> path;
  std::vector<float> corners;

  const dtMeshTile& tile() const { return *static_cast<const dtNavMesh*>(mesh.get())->getTile(0); }
  std::array<float, 3> half_extents() const {
    const Vec3 e = query_half_extents(params);
    return {static_cast<float>(e.x()), static_cast<float>(e.z()), static_cast<float>(e.y())};
  }
  static Vec3 query_half_extents(const NavMeshParams& p) {
    const double h = std::max(0.5, 2.0 * p.agent_radius);
    return {h, h, 0.5 * p.agent_height};
  }
  Door& door(const std::string& name) {
    for (Door& d : doors)
      if (d.zone.name == name) return d;
    throw std::invalid_argument("unknown door '" + name + "'");
  }

  // Takes ownership of `data` (dtAlloc'd Detour tile data), sets up the mesh, query and doors.
  static std::unique_ptr<Impl> make(const NavMeshParams& params, std::vector<DoorZone> zones,
                                    unsigned char* data, int size);
};

std::unique_ptr<NavMesh::Impl> NavMesh::Impl::make(const NavMeshParams& params,
                                                   std::vector<DoorZone> zones, unsigned char* data,
                                                   int size) {
  auto impl = std::make_unique<Impl>();
  impl->params = params;
  impl->mesh.reset(dtAllocNavMesh());
  if (!impl->mesh) {
    dtFree(data);
    throw std::runtime_error("Detour: out of memory allocating the navmesh");
  }
  // On success the mesh owns `data`; on failure the tile was never added and we free it.
  if (dtStatusFailed(impl->mesh->init(data, size, DT_TILE_FREE_DATA))) {
    dtFree(data);
    throw std::runtime_error("Detour: cannot initialise the navmesh from its tile data");
  }
  const dtMeshTile& tile = impl->tile();
  impl->polys = tile.header->polyCount;

  impl->query.reset(dtAllocNavMeshQuery());
  const int nodes = std::clamp(2 * impl->polys, 2048, 65535);
  if (!impl->query || dtStatusFailed(impl->query->init(impl->mesh.get(), nodes)))
    throw std::runtime_error("Detour: cannot initialise the navmesh query");
  impl->filter.setIncludeFlags(kWalk | kDoor);
  impl->filter.setExcludeFlags(kClosed);
  impl->avoid_filter.setIncludeFlags(kWalk | kDoor);
  impl->avoid_filter.setExcludeFlags(kClosed | kAvoid);
  impl->any_filter.setIncludeFlags(0xffff);
  impl->any_filter.setExcludeFlags(0);
  impl->path.resize(static_cast<std::size_t>(std::max(impl->polys, 1)));
  impl->corners.resize(3 * (impl->path.size() + 2));

  for (DoorZone& z : zones) impl->doors.push_back({std::move(z), {}, true});
  // Flags are reset from the area ids, so a cache saved with closed doors loads them open. Each
  // door polygon goes to the door with its area id whose box is nearest its centroid.
  const dtPolyRef base = impl->mesh->getPolyRefBase(&tile);
  for (int i = 0; i < impl->polys; ++i) {
    const dtPoly& poly = tile.polys[i];
    const dtPolyRef ref = base | static_cast<dtPolyRef>(i);
    const unsigned char area = poly.getArea();
    impl->mesh->setPolyFlags(ref, area == RC_WALKABLE_AREA ? kWalk : kDoor);
    if (area == RC_WALKABLE_AREA || poly.getType() != DT_POLYTYPE_GROUND) continue;
    Vec2 centroid = Vec2::Zero();
    for (unsigned k = 0; k < poly.vertCount; ++k) {
      const Vec3 v = from_recast(&tile.verts[3 * poly.verts[k]]);
      centroid += v.head<2>();
    }
    centroid /= static_cast<double>(std::max<unsigned>(poly.vertCount, 1));
    Door* best = nullptr;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t d = 0; d < impl->doors.size(); ++d) {
      if (door_area(d) != area) continue;
      const double dist = box_distance(impl->doors[d].zone, centroid);
      if (dist < best_distance) {
        best_distance = dist;
        best = &impl->doors[d];
      }
    }
    if (best != nullptr) best->polys.push_back(ref);
  }
  return impl;
}

NavMesh::NavMesh(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NavMesh::NavMesh(NavMesh&&) noexcept = default;
NavMesh& NavMesh::operator=(NavMesh&&) noexcept = default;
NavMesh::~NavMesh() = default;

NavMesh NavMesh::build(const TriangleMesh& deck, const NavMeshParams& params,
                       std::span<const DoorZone> doors) {
  check_params(params);
  check_doors(doors);
  if (deck.triangles.empty() || deck.vertices.empty())
    throw std::runtime_error("NavMesh::build: the deck mesh is empty");
  if (deck.vertices.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 3) ||
      deck.triangles.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 3))
    throw std::invalid_argument("NavMesh::build: mesh too large for Recast");

  std::vector<float> verts;
  verts.reserve(3 * deck.vertices.size());
  for (const Vec3& v : deck.vertices) {
    if (!v.allFinite()) throw std::invalid_argument("NavMesh::build: non-finite vertex");
    const auto r = to_recast(v);
    verts.insert(verts.end(), r.begin(), r.end());
  }
  std::vector<int> tris;
  tris.reserve(3 * deck.triangles.size());
  for (const auto& t : deck.triangles)
    for (std::uint32_t i : t) {
      if (i >= deck.vertices.size())
        throw std::invalid_argument("NavMesh::build: triangle index out of range");
      tris.push_back(static_cast<int>(i));
    }
  const int nv = static_cast<int>(deck.vertices.size());
  const int nt = static_cast<int>(deck.triangles.size());

  rcConfig cfg{};
  cfg.cs = static_cast<float>(params.cell_size);
  cfg.ch = static_cast<float>(params.cell_height);
  cfg.walkableSlopeAngle = static_cast<float>(params.max_slope_deg);
  cfg.walkableHeight = static_cast<int>(std::ceil(params.agent_height / params.cell_height));
  cfg.walkableClimb = static_cast<int>(std::floor(params.max_climb / params.cell_height));
  cfg.walkableRadius = static_cast<int>(std::ceil(params.agent_radius / params.cell_size));
  cfg.maxEdgeLen = static_cast<int>(12.0 / params.cell_size);
  cfg.maxSimplificationError = 1.3f;  // cells
  // Small regions are kept: Recast would count a door's region as an island (its neighbours
  // have another area id) and delete narrow doors.
  cfg.minRegionArea = 0;
  cfg.mergeRegionArea = 20 * 20;
  cfg.maxVertsPerPoly = kVertsPerPoly;
  cfg.detailSampleDist = static_cast<float>(6.0 * params.cell_size);
  cfg.detailSampleMaxError = static_cast<float>(params.cell_height);
  rcCalcBounds(verts.data(), nv, cfg.bmin, cfg.bmax);
  rcCalcGridSize(cfg.bmin, cfg.bmax, cfg.cs, &cfg.width, &cfg.height);
  // Detour stores vertices as 16-bit cell coordinates.
  if (cfg.width <= 0 || cfg.height <= 0 || cfg.width >= 0xffff || cfg.height >= 0xffff)
    throw std::runtime_error("NavMesh::build: deck of " + std::to_string(cfg.width) + " x " +
                             std::to_string(cfg.height) +
                             " cells does not fit one tile; use a larger cell_size");
  if (cfg.walkableHeight > 255 || cfg.walkableClimb > 255)
    throw std::invalid_argument(
        "NavMeshParams: agent_height and max_climb must be below 255 "
        "cell heights");

  rcContext ctx(false);
  const auto fail = [](const char* step) {
    return std::runtime_error(std::string("Recast failed to ") + step);
  };

  std::unique_ptr<rcHeightfield, HeightfieldDeleter> solid(rcAllocHeightfield());
  if (!solid ||
      !rcCreateHeightfield(&ctx, *solid, cfg.width, cfg.height, cfg.bmin, cfg.bmax, cfg.cs, cfg.ch))
    throw fail("create the heightfield");
  std::vector<unsigned char> areas(static_cast<std::size_t>(nt), RC_NULL_AREA);
  rcMarkWalkableTriangles(&ctx, cfg.walkableSlopeAngle, verts.data(), nv, tris.data(), nt,
                          areas.data());
  if (!rcRasterizeTriangles(&ctx, verts.data(), nv, tris.data(), areas.data(), nt, *solid,
                            cfg.walkableClimb))
    throw fail("rasterise the triangles");
  rcFilterLowHangingWalkableObstacles(&ctx, cfg.walkableClimb, *solid);
  rcFilterLedgeSpans(&ctx, cfg.walkableHeight, cfg.walkableClimb, *solid);
  rcFilterWalkableLowHeightSpans(&ctx, cfg.walkableHeight, *solid);

  std::unique_ptr<rcCompactHeightfield, CompactDeleter> chf(rcAllocCompactHeightfield());
  if (!chf || !rcBuildCompactHeightfield(&ctx, cfg.walkableHeight, cfg.walkableClimb, *solid, *chf))
    throw fail("build the compact heightfield");
  solid.reset();
  if (!rcErodeWalkableArea(&ctx, cfg.walkableRadius, *chf)) throw fail("erode the walkable area");

  // Doors after erosion, so that they mark only what an agent can reach.
  const float y_low = cfg.bmin[1] - 1.0f;
  const float y_high = cfg.bmax[1] + 1.0f;
  for (std::size_t i = 0; i < doors.size(); ++i) {
    const DoorZone& d = doors[i];
    if (!d.outline.empty()) {  // Recast's frame: x, up, -y
      std::vector<float> v;
      for (const Vec2& p : d.outline) v.insert(v.end(), {static_cast<float>(p.x()), 0.0f, static_cast<float>(-p.y())});
      rcMarkConvexPolyArea(&ctx, v.data(), static_cast<int>(d.outline.size()), y_low, y_high, door_area(i), *chf);
      continue;
    }
    const float bmin[3] = {static_cast<float>(d.min.x()), y_low, static_cast<float>(-d.max.y())};
    const float bmax[3] = {static_cast<float>(d.max.x()), y_high, static_cast<float>(-d.min.y())};
    rcMarkBoxArea(&ctx, bmin, bmax, door_area(i), *chf);
  }

  if (!rcBuildDistanceField(&ctx, *chf)) throw fail("build the distance field");
  if (!rcBuildRegions(&ctx, *chf, 0, cfg.minRegionArea, cfg.mergeRegionArea))
    throw fail("build regions");
  std::unique_ptr<rcContourSet, ContourDeleter> contours(rcAllocContourSet());
  if (!contours ||
      !rcBuildContours(&ctx, *chf, cfg.maxSimplificationError, cfg.maxEdgeLen, *contours))
    throw fail("build contours");
  std::unique_ptr<rcPolyMesh, PolyMeshDeleter> pmesh(rcAllocPolyMesh());
  if (!pmesh || !rcBuildPolyMesh(&ctx, *contours, cfg.maxVertsPerPoly, *pmesh))
    throw fail("build the polygon mesh");
  if (pmesh->npolys == 0) throw std::runtime_error("NavMesh::build: nothing is walkable");
  std::unique_ptr<rcPolyMeshDetail, DetailDeleter> dmesh(rcAllocPolyMeshDetail());
  if (!dmesh || !rcBuildPolyMeshDetail(&ctx, *pmesh, *chf, cfg.detailSampleDist,
                                       cfg.detailSampleMaxError, *dmesh))
    throw fail("build the detail mesh");

  std::vector<unsigned short> flags(static_cast<std::size_t>(pmesh->npolys));
  for (int i = 0; i < pmesh->npolys; ++i)
    flags[static_cast<std::size_t>(i)] = pmesh->areas[i] == RC_WALKABLE_AREA ? kWalk : kDoor;

  dtNavMeshCreateParams create{};
  create.verts = pmesh->verts;
  create.vertCount = pmesh->nverts;
  create.polys = pmesh->polys;
  create.polyAreas = pmesh->areas;
  create.polyFlags = flags.data();
  create.polyCount = pmesh->npolys;
  create.nvp = pmesh->nvp;
  create.detailMeshes = dmesh->meshes;
  create.detailVerts = dmesh->verts;
  create.detailVertsCount = dmesh->nverts;
  create.detailTris = dmesh->tris;
  create.detailTriCount = dmesh->ntris;
  create.walkableHeight = static_cast<float>(params.agent_height);
  create.walkableRadius = static_cast<float>(params.agent_radius);
  create.walkableClimb = static_cast<float>(params.max_climb);
  rcVcopy(create.bmin, pmesh->bmin);
  rcVcopy(create.bmax, pmesh->bmax);
  create.cs = cfg.cs;
  create.ch = cfg.ch;
  create.buildBvTree = true;
  unsigned char* data = nullptr;
  int size = 0;
  if (!dtCreateNavMeshData(&create, &data, &size))
    throw std::runtime_error("Detour failed to create the navmesh data");

  auto impl = Impl::make(params, std::vector<DoorZone>(doors.begin(), doors.end()), data, size);
  impl->key = cache_key(deck, params, doors);
  return NavMesh(std::move(impl));
}

std::optional<std::vector<Vec3>> NavMesh::find_path(const Vec3& from, const Vec3& to) const {
  Impl& m = *impl_;
  if (m.avoided > 0) {
    // Round the avoided doors when a route does; through them when it must, or when it starts
    // or ends in one (whoever is in the smoke walks out of it; a goal inside it is still the goal).
    const auto ext = m.half_extents();
    const auto start = to_recast(from), end = to_recast(to);
    dtPolyRef start_ref = 0, end_ref = 0;
    float start_pt[3], end_pt[3];
    unsigned short start_flags = 0, end_flags = 0;
    const bool ends_found =
        dtStatusSucceed(m.query->findNearestPoly(start.data(), ext.data(), &m.filter, &start_ref, start_pt)) && start_ref != 0 &&
        dtStatusSucceed(m.query->findNearestPoly(end.data(), ext.data(), &m.filter, &end_ref, end_pt)) && end_ref != 0 &&
        dtStatusSucceed(m.mesh->getPolyFlags(start_ref, &start_flags)) && dtStatusSucceed(m.mesh->getPolyFlags(end_ref, &end_flags));
    if (ends_found && !((start_flags | end_flags) & kAvoid))
      if (auto round = find_path_with(m.avoid_filter, from, to)) return round;
  }
  return find_path_with(m.filter, from, to);
}

std::optional<std::vector<Vec3>> NavMesh::find_path_with(const dtQueryFilter& filter, const Vec3& from, const Vec3& to) const {
  Impl& m = *impl_;
  const auto ext = m.half_extents();
  const auto start = to_recast(from);
  const auto end = to_recast(to);
  dtPolyRef start_ref = 0;
  dtPolyRef end_ref = 0;
  float start_pt[3];
  float end_pt[3];
  if (dtStatusFailed(
          m.query->findNearestPoly(start.data(), ext.data(), &filter, &start_ref, start_pt)) ||
      start_ref == 0)
    return std::nullopt;
  if (dtStatusFailed(
          m.query->findNearestPoly(end.data(), ext.data(), &filter, &end_ref, end_pt)) ||
      end_ref == 0)
    return std::nullopt;

  int npath = 0;
  const dtStatus status = m.query->findPath(start_ref, end_ref, start_pt, end_pt, &filter,
                                            m.path.data(), &npath, static_cast<int>(m.path.size()));
  // Detour answers an unreachable end with a partial path to the nearest reachable polygon.
  if (dtStatusFailed(status) || dtStatusDetail(status, DT_PARTIAL_RESULT) || npath == 0 ||
      m.path[static_cast<std::size_t>(npath - 1)] != end_ref)
    return std::nullopt;

  int ncorners = 0;
  const int max_corners = static_cast<int>(m.corners.size() / 3);
  if (dtStatusFailed(m.query->findStraightPath(start_pt, end_pt, m.path.data(), npath,
                                               m.corners.data(), nullptr, nullptr, &ncorners,
                                               max_corners, 0)) ||
      ncorners == 0)
    return std::nullopt;

  std::vector<Vec3> corners;
  corners.reserve(static_cast<std::size_t>(ncorners));
  for (int i = 0; i < ncorners; ++i)
    corners.push_back(from_recast(&m.corners[3 * static_cast<std::size_t>(i)]));
  // The last corner must be where we asked to go (up to the snapping box), or the path is partial.
  const Vec3 e = query_half_extents();
  const Vec3 miss = (corners.back() - to).cwiseAbs();
  if (miss.head<2>().norm() > std::sqrt(2.0) * e.x() + 1e-3 || miss.z() > e.z() + 1e-3)
    return std::nullopt;
  return corners;
}

void NavMesh::set_door_open(const std::string& name, bool open) {
  Impl::Door& door = impl_->door(name);
  door.open = open;
  for (dtPolyRef ref : door.polys) impl_->mesh->setPolyFlags(ref, door.flags());
}

void NavMesh::set_door_avoided(const std::string& name, bool avoided) {
  Impl::Door& door = impl_->door(name);
  if (door.avoided == avoided) return;
  door.avoided = avoided;
  impl_->avoided += avoided ? 1 : -1;
  for (dtPolyRef ref : door.polys) impl_->mesh->setPolyFlags(ref, door.flags());
}

bool NavMesh::door_open(const std::string& name) const { return impl_->door(name).open; }

std::vector<DoorZone> NavMesh::doors() const {
  std::vector<DoorZone> out;
  out.reserve(impl_->doors.size());
  for (const auto& d : impl_->doors) out.push_back(d.zone);
  return out;
}

bool NavMesh::on_mesh(const Vec3& p, double tolerance) const {
  if (!(tolerance >= 0.0)) return false;
  const double vertical = impl_->params.max_climb + impl_->params.cell_height;
  const float ext[3] = {static_cast<float>(tolerance), static_cast<float>(vertical),
                        static_cast<float>(tolerance)};
  const auto center = to_recast(p);
  dtPolyRef ref = 0;
  float nearest[3];
  if (dtStatusFailed(
          impl_->query->findNearestPoly(center.data(), ext, &impl_->any_filter, &ref, nearest)) ||
      ref == 0)
    return false;
  const Vec3 d = (from_recast(nearest) - p).cwiseAbs();
  // Detour works in float: allow its rounding.
  return d.head<2>().norm() <= tolerance + 1e-4 && d.z() <= vertical + 1e-4;
}

std::vector<std::vector<Vec2>> NavMesh::walkable_polygons() const {
  const dtMeshTile& tile = impl_->tile();
  std::vector<std::vector<Vec2>> out;
  out.reserve(static_cast<std::size_t>(impl_->polys));
  for (int i = 0; i < impl_->polys; ++i) {
    const dtPoly& poly = tile.polys[i];
    if (poly.getType() != DT_POLYTYPE_GROUND) continue;
    std::vector<Vec2> outline;
    outline.reserve(poly.vertCount);
    for (unsigned k = 0; k < poly.vertCount; ++k)
      outline.push_back(from_recast(&tile.verts[3 * poly.verts[k]]).head<2>());
    if (polygon_area(outline) < 0.0) std::reverse(outline.begin(), outline.end());
    out.push_back(std::move(outline));
  }
  return out;
}

int NavMesh::polygon_count() const { return impl_->polys; }
const NavMeshParams& NavMesh::params() const { return impl_->params; }
Vec3 NavMesh::query_half_extents() const { return Impl::query_half_extents(impl_->params); }

dtNavMesh* NavMesh::detour_mesh() const { return impl_->mesh.get(); }

// ---- cache ------------------------------------------------------------------------------------

std::uint64_t NavMesh::cache_key(const TriangleMesh& deck, const NavMeshParams& params,
                                 std::span<const DoorZone> doors) {
  Fnv1a h;
  h.u64(kFormatVersion);
  h.u64(deck.vertices.size());
  for (const Vec3& v : deck.vertices) {
    h.f64(v.x());
    h.f64(v.y());
    h.f64(v.z());
  }
  h.u64(deck.triangles.size());
  for (const auto& t : deck.triangles) h.bytes(t.data(), sizeof(t));
  for (double v : {params.cell_size, params.cell_height, params.agent_radius, params.agent_height,
                   params.max_climb, params.max_slope_deg})
    h.f64(v);
  h.u64(doors.size());
  for (const DoorZone& d : doors) {
    h.u64(d.name.size());
    h.bytes(d.name.data(), d.name.size());
    for (double v : {d.min.x(), d.min.y(), d.max.x(), d.max.y()}) h.f64(v);
    if (d.outline.empty()) continue;  // a box's key is as before outlines were
    h.u64(d.outline.size());
    for (const Vec2& p : d.outline) {
      h.f64(p.x());
      h.f64(p.y());
    }
  }
  return h.value();
}

namespace {

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const char*>(p);
    buf_.insert(buf_.end(), c, c + n);
  }
  std::vector<char>& buffer() { return buf_; }

 private:
  std::vector<char> buf_;
};

// Bounds-checked reads; any overrun marks the reader bad and yields zeros.
class Reader {
 public:
  explicit Reader(std::span<const char> data) : data_(data) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    bytes(&v, sizeof v);
    return v;
  }
  bool bytes(void* out, std::size_t n) {
    if (!ok_ || n > data_.size() - pos_) {
      ok_ = false;
      return false;
    }
    std::memcpy(out, data_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  bool ok() const { return ok_; }

 private:
  std::span<const char> data_;
  std::size_t pos_{0};
  bool ok_{true};
};

std::uint64_t checksum(std::span<const char> bytes) {
  Fnv1a h;
  h.bytes(bytes.data(), bytes.size());
  return h.value();
}

}  // namespace

void NavMesh::save(const std::filesystem::path& file) const {
  // Everything load() needs besides the key: parameters, door zones, Detour's tile data.
  const dtMeshTile& tile = impl_->tile();
  Writer w;
  w.bytes(kMagic.data(), kMagic.size());
  w.put(kFormatVersion);
  w.put(kByteOrderMark);
  w.put(impl_->key);
  for (double v :
       {impl_->params.cell_size, impl_->params.cell_height, impl_->params.agent_radius,
        impl_->params.agent_height, impl_->params.max_climb, impl_->params.max_slope_deg})
    w.put(v);
  w.put(static_cast<std::uint64_t>(impl_->doors.size()));
  for (const auto& d : impl_->doors) {
    w.put(static_cast<std::uint64_t>(d.zone.name.size()));
    w.bytes(d.zone.name.data(), d.zone.name.size());
    for (double v : {d.zone.min.x(), d.zone.min.y(), d.zone.max.x(), d.zone.max.y()}) w.put(v);
    w.put(static_cast<std::uint64_t>(d.zone.outline.size()));
    for (const Vec2& p : d.zone.outline) {
      w.put(p.x());
      w.put(p.y());
    }
  }
  w.put(static_cast<std::uint64_t>(tile.dataSize));
  w.bytes(tile.data, static_cast<std::size_t>(tile.dataSize));
  w.put(checksum(w.buffer()));

  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::filesystem::path tmp = file;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(w.buffer().data(), static_cast<std::streamsize>(w.buffer().size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write navmesh cache " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot rename navmesh cache to " + file.string() + ": " +
                             ec.message());
  }
}

std::optional<NavMesh> NavMesh::load(const std::filesystem::path& file,
                                     std::uint64_t expected_key) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  if (bytes.size() < kMagic.size() + sizeof(std::uint64_t)) return std::nullopt;
  const std::span<const char> body(bytes.data(), bytes.size() - sizeof(std::uint64_t));
  std::uint64_t stored_sum = 0;
  std::memcpy(&stored_sum, bytes.data() + body.size(), sizeof stored_sum);
  if (stored_sum != checksum(body)) return std::nullopt;

  Reader r(body);
  std::array<char, 8> magic{};
  r.bytes(magic.data(), magic.size());
  if (magic != kMagic || r.get<std::uint32_t>() != kFormatVersion ||
      r.get<std::uint32_t>() != kByteOrderMark || r.get<std::uint64_t>() != expected_key)
    return std::nullopt;
  NavMeshParams params;
  for (double* v : {&params.cell_size, &params.cell_height, &params.agent_radius,
                    &params.agent_height, &params.max_climb, &params.max_slope_deg})
    *v = r.get<double>();
  const auto ndoors = r.get<std::uint64_t>();
  if (!r.ok() || ndoors > r.remaining()) return std::nullopt;
  std::vector<DoorZone> doors(static_cast<std::size_t>(ndoors));
  for (DoorZone& d : doors) {
    const auto len = r.get<std::uint64_t>();
    if (!r.ok() || len > r.remaining()) return std::nullopt;
    d.name.resize(static_cast<std::size_t>(len));
    r.bytes(d.name.data(), d.name.size());
    d.min.x() = r.get<double>();
    d.min.y() = r.get<double>();
    d.max.x() = r.get<double>();
    d.max.y() = r.get<double>();
    const auto vertices = r.get<std::uint64_t>();
    if (!r.ok() || vertices > r.remaining() / 16) return std::nullopt;
    d.outline.resize(static_cast<std::size_t>(vertices));
    for (Vec2& p : d.outline) {
      p.x() = r.get<double>();
      p.y() = r.get<double>();
    }
  }
  const auto size = r.get<std::uint64_t>();
  if (!r.ok() || size == 0 || size != r.remaining() ||
      size > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    return std::nullopt;
  auto* data = static_cast<unsigned char*>(dtAlloc(static_cast<int>(size), DT_ALLOC_PERM));
  if (data == nullptr || !r.bytes(data, static_cast<std::size_t>(size))) {
    dtFree(data);
    return std::nullopt;
  }
  try {
    check_params(params);
    check_doors(doors);
  } catch (const std::invalid_argument&) {
    dtFree(data);
    return std::nullopt;
  }
  try {
    auto impl = Impl::make(params, std::move(doors), data, static_cast<int>(size));
    impl->key = expected_key;
    return NavMesh(std::move(impl));
  } catch (const std::runtime_error&) {
    return std::nullopt;  // make() has freed or adopted `data`
  }
}

}  // namespace velos::nav
