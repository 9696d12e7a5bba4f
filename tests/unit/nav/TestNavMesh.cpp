#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "common/nav/DeckMesh.hpp"
#include "common/nav/DistanceField.hpp"
#include "common/nav/NavMesh.hpp"
#include "common/nav/Polygon.hpp"

namespace fs = std::filesystem;
using velos::Vec2;
using velos::Vec3;
using velos::nav::DoorZone;
using velos::nav::load_mesh;
using velos::nav::NavMesh;
using velos::nav::NavMeshParams;
using velos::nav::TriangleMesh;
using velos::nav::UpAxis;

namespace {

// 20 m x 10 m floor, wall across x = 10 with a 1.2 m gap for y in [7.4, 8.6].
const fs::path kDeckFile = fs::path(VELOS_SOURCE_DIR) / "tests/data/nav/wall-gap.obj";
const std::vector<DoorZone> kDoors{{"gap", {9.5, 7.4}, {10.5, 8.6}}};
const Vec3 kFrom{2, 2, 0};
const Vec3 kTo{18, 2, 0};
const Vec2 kGap{10, 8};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("velos-nav-navmesh-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Writes `mesh` as OBJ; with y_up, in a y-up frame (ship (x, y, z) -> file (x, z, -y)).
void write_obj(const fs::path& file, const TriangleMesh& mesh, bool y_up) {
  std::ofstream out(file);
  for (const Vec3& v : mesh.vertices) {
    if (y_up)
      out << "v " << v.x() << ' ' << v.z() << ' ' << -v.y() << '\n';
    else
      out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  }
  for (const auto& t : mesh.triangles)
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

double plan_length(const std::vector<Vec3>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    length += (path[i].head<2>() - path[i - 1].head<2>()).norm();
  return length;
}

NavMesh deck() { return NavMesh::build(load_mesh(kDeckFile), NavMeshParams{}, kDoors); }

// Shortest route from kFrom to kTo that keeps `clearance` from the end of the south wall
// (10, 7.4): through the point (10, 7.4 + clearance).
double shortest_route(double clearance) {
  const Vec2 corner(10.0, 7.4 + clearance);
  return (corner - kFrom.head<2>()).norm() + (kTo.head<2>() - corner).norm();
}

void expect_same_path(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT((a[i] - b[i]).norm(), tol) << "corner " << i;
}

}  // namespace

TEST(NavMesh, PathGoesRoundThroughTheGap) {
  const NavMesh mesh = deck();
  const auto path = mesh.find_path(kFrom, kTo);
  ASSERT_TRUE(path.has_value());
  ASSERT_GE(path->size(), 3u);
  EXPECT_LT((path->front() - kFrom).head<2>().norm(), 1e-3);
  EXPECT_LT((path->back() - kTo).head<2>().norm(), 1e-3);
  for (const Vec3& c : *path) EXPECT_NEAR(c.z(), 0.0, 0.1);

  double nearest_gap = 1e9;
  for (const Vec3& c : *path) nearest_gap = std::min(nearest_gap, (c.head<2>() - kGap).norm());
  EXPECT_LT(nearest_gap, 1.0);

  // The straight line is 16 m. Round the wall end with the agent's 0.25 m clearance it is
  // 19.58 m. Recast rounds the clearance up to whole cells (3 x 0.1 m) plus the wall's own cell
  // and simplifies contours within 1.3 cells, so the corner sits 0.25-0.55 m past the wall end;
  // the length grows by about 1.15 m per metre of clearance: expect 19.5-19.95 m.
  const double length = plan_length(*path);
  EXPECT_GT(length, 16.0 + 3.0);
  EXPECT_GT(length, shortest_route(0.25) - 0.1);
  EXPECT_LT(length, shortest_route(0.55) + 0.05);
  std::cout << "path length " << length << " m, " << path->size() << " corners, nearest the gap "
            << nearest_gap << " m\n";
}

TEST(NavMesh, PathOnOneSideIsStraight) {
  const NavMesh mesh = deck();
  const auto path = mesh.find_path({2, 2, 0}, {8, 6, 0});
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->size(), 2u);
  EXPECT_NEAR(plan_length(*path), std::hypot(6.0, 4.0), 1e-3);
}

TEST(NavMesh, ClosedDoorBlocksAndReopeningRestores) {
  NavMesh mesh = deck();
  const auto open_path = mesh.find_path(kFrom, kTo);
  ASSERT_TRUE(open_path.has_value());
  EXPECT_TRUE(mesh.door_open("gap"));

  mesh.set_door_open("gap", false);
  EXPECT_FALSE(mesh.door_open("gap"));
  EXPECT_FALSE(mesh.find_path(kFrom, kTo).has_value());
  EXPECT_FALSE(mesh.find_path(kTo, kFrom).has_value());
  // Either side on its own is still fine.
  EXPECT_TRUE(mesh.find_path(kFrom, {8, 8, 0}).has_value());
  // Just across the closed door: Detour would give a partial path ending near it.
  EXPECT_FALSE(mesh.find_path({9, 8, 0}, {11, 8, 0}).has_value());

  mesh.set_door_open("gap", true);
  const auto again = mesh.find_path(kFrom, kTo);
  ASSERT_TRUE(again.has_value());
  expect_same_path(*open_path, *again, 1e-9);
}

// A smoky zone (an avoided door): routes go round it while they can, through it when they must.
TEST(NavMesh, AvoidedDoorIsRoundedWhileAnotherWayExists) {
  const std::vector<DoorZone> doors{kDoors[0], {"smoke", {3.0, 1.0}, {7.0, 5.0}}};
  NavMesh mesh = NavMesh::build(load_mesh(kDeckFile), NavMeshParams{}, doors);
  auto crosses_smoke = [](const std::vector<Vec3>& path) {
    for (std::size_t i = 1; i < path.size(); ++i)
      for (int k = 0; k <= 20; ++k) {  // samples every 5% of each segment
        const Vec3 p = path[i - 1] + (path[i] - path[i - 1]) * (k / 20.0);
        if (p.x() > 3.0 && p.x() < 7.0 && p.y() > 1.0 && p.y() < 5.0) return true;
      }
    return false;
  };
  const Vec3 west{1.5, 3.0, 0}, east{8.5, 3.0, 0};
  const auto straight = mesh.find_path(west, east);
  ASSERT_TRUE(straight.has_value());
  EXPECT_TRUE(crosses_smoke(*straight));
  mesh.set_door_avoided("smoke", true);
  const auto round = mesh.find_path(west, east);
  ASSERT_TRUE(round.has_value());
  EXPECT_FALSE(crosses_smoke(*round));
  EXPECT_GT(plan_length(*round), plan_length(*straight) + 1.0);
  // Out of the smoke from inside it: still a path; and the gap, avoided too, is the only way east.
  EXPECT_TRUE(mesh.find_path({5.0, 3.0, 0}, west).has_value());
  mesh.set_door_avoided("gap", true);
  EXPECT_TRUE(mesh.find_path(kFrom, kTo).has_value());
  // A closed door stays closed whatever its avoidance; un-avoiding restores the straight path.
  mesh.set_door_open("gap", false);
  EXPECT_FALSE(mesh.find_path(kFrom, kTo).has_value());
  mesh.set_door_avoided("smoke", false);
  const auto again = mesh.find_path(west, east);
  ASSERT_TRUE(again.has_value());
  expect_same_path(*straight, *again, 1e-9);
}

// A polygon door (a hazard zone given as a convex polygon): closed, routes go round it, not round
// its bounds; its outline survives the cache.
TEST(NavMesh, PolygonDoorIsBakedAsItsOutline) {
  // A triangle west of the wall, from past the south edge of the floor, its long edge facing
  // north-west: (3, -1), (7, -1), (7, 3).
  DoorZone triangle{"fire", {3.0, -1.0}, {7.0, 3.0}, {{3.0, -1.0}, {7.0, -1.0}, {7.0, 3.0}}};
  const std::vector<DoorZone> doors{kDoors[0], triangle};
  NavMesh mesh = NavMesh::build(load_mesh(kDeckFile), NavMeshParams{}, doors);
  // More than 0.15 m inside it (Recast marks whole cells of 0.1 m, so an edge is off by up to one
  // diagonal cell, 0.14 m).
  auto in_triangle = [](const Vec3& p) {
    constexpr double m = 0.15;
    return p.x() < 7.0 - m && (p.x() - 4.0 - p.y()) / std::sqrt(2.0) > m;
  };
  auto crosses = [&](const std::vector<Vec3>& path) {
    for (std::size_t i = 1; i < path.size(); ++i)
      for (int k = 0; k <= 40; ++k)
        if (in_triangle(path[i - 1] + (path[i] - path[i - 1]) * (k / 40.0))) return true;
    return false;
  };
  const Vec3 a{2.0, 1.5, 0}, b{8.5, 1.5, 0};
  auto corners = [](const std::vector<Vec3>& path) {
    std::string s;
    for (const Vec3& p : path) s += " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
    return s;
  };
  ASSERT_TRUE(mesh.find_path(a, b).has_value());
  EXPECT_TRUE(crosses(*mesh.find_path(a, b))) << corners(*mesh.find_path(a, b));
  mesh.set_door_open("fire", false);
  const auto round = mesh.find_path(a, b);
  ASSERT_TRUE(round.has_value()) << "round the triangle's north-west edge";
  EXPECT_FALSE(crosses(*round)) << corners(*round);
  // The bounds' north-west corner is outside the triangle, and stays walkable.
  EXPECT_TRUE(mesh.find_path(a, {3.8, 2.2, 0}).has_value());

  const fs::path dir = scratch("polygon-door");
  mesh.set_door_open("fire", true);
  mesh.save(dir / "deck.navmesh");
  const auto key = NavMesh::cache_key(load_mesh(kDeckFile), NavMeshParams{}, doors);
  auto loaded = NavMesh::load(dir / "deck.navmesh", key);
  ASSERT_TRUE(loaded.has_value());
  ASSERT_EQ(loaded->doors().size(), 2u);
  EXPECT_EQ(loaded->doors()[1].outline.size(), 3u);
  DoorZone as_box{"fire", {3.0, -1.0}, {7.0, 3.0}, {}};
  EXPECT_NE(key, NavMesh::cache_key(load_mesh(kDeckFile), NavMeshParams{}, std::vector<DoorZone>{kDoors[0], as_box}))
      << "an outline is part of the key";
  DoorZone bent{"bent", {0, 0}, {2, 2}, {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}}};
  EXPECT_THROW(NavMesh::build(load_mesh(kDeckFile), NavMeshParams{}, std::vector<DoorZone>{bent}), std::invalid_argument);
}

TEST(NavMesh, UnknownDoorThrows) {
  NavMesh mesh = deck();
  EXPECT_THROW(mesh.set_door_open("nope", false), std::invalid_argument);
  EXPECT_THROW((void)mesh.door_open("nope"), std::invalid_argument);
  ASSERT_EQ(mesh.doors().size(), 1u);
  EXPECT_EQ(mesh.doors()[0].name, "gap");
}

TEST(NavMesh, OffMeshEndsGiveNullopt) {
  const NavMesh mesh = deck();
  EXPECT_FALSE(mesh.find_path({-5, -5, 0}, kTo).has_value());
  EXPECT_FALSE(mesh.find_path(kFrom, {30, 2, 0}).has_value());
  EXPECT_FALSE(mesh.find_path(kFrom, {18, 2, 5}).has_value());  // 5 m above the deck
}

TEST(NavMesh, OnMesh) {
  const NavMesh mesh = deck();
  EXPECT_TRUE(mesh.on_mesh({2, 2, 0}, 0.01));
  EXPECT_TRUE(mesh.on_mesh({10, 8, 0}, 0.01));    // in the door
  EXPECT_FALSE(mesh.on_mesh({10, 2, 0}, 0.1));    // on the wall
  EXPECT_TRUE(mesh.on_mesh({10, 2, 0}, 1.0));     // the mesh is within 1 m of it
  EXPECT_FALSE(mesh.on_mesh({0.05, 5, 0}, 0.1));  // eroded margin at the deck's edge
  EXPECT_FALSE(mesh.on_mesh({-3, 5, 0}, 0.5));
  EXPECT_FALSE(mesh.on_mesh({5, 5, 1.5}, 0.1));
}

TEST(NavMesh, WalkablePolygonsCoverTheErodedDeck) {
  const NavMesh mesh = deck();
  const auto polygons = mesh.walkable_polygons();
  ASSERT_EQ(static_cast<int>(polygons.size()), mesh.polygon_count());
  double area = 0.0;
  int containing_wall = 0;
  int containing_start = 0;
  for (const auto& p : polygons) {
    ASSERT_GE(p.size(), 3u);
    const double a = velos::nav::polygon_area(p);
    EXPECT_GT(a, 0.0);  // counter-clockwise
    area += a;
    containing_wall += velos::nav::polygon_contains(p, Vec2(10.0, 3.0)) ? 1 : 0;
    containing_start += velos::nav::polygon_contains(p, Vec2(2.0, 2.0)) ? 1 : 0;
  }
  EXPECT_EQ(containing_wall, 0);
  EXPECT_EQ(containing_start, 1);
  // Two halves of about (10 - 2 x 0.35) x (10 - 2 x 0.35) m plus the door passage.
  EXPECT_GT(area, 2 * 9.2 * 9.2);
  EXPECT_LT(area, 2 * 9.5 * 9.5 + 1.0);
}

TEST(NavMesh, WalkablePolygonsFeedTheDistanceField) {
  const NavMesh mesh = deck();
  const auto polygons = mesh.walkable_polygons();
  velos::nav::DistanceField field(polygons, 0.1);
  // The mesh edge runs 0.3-0.4 m inside the deck's edges and beside the wall.
  EXPECT_NEAR(field.distance({5, 5}), 5.0 - 0.4, 0.1);
  EXPECT_NEAR(field.distance({2, 2}), 2.0 - 0.4, 0.1);
  EXPECT_EQ(field.distance({10, 3}), 0.0);
  EXPECT_GT(field.distance({10, 8}), 0.1);                // in the gap
  EXPECT_GT(field.gradient({2, 3}).x(), 0.9);             // nearest edge: x = 0.4
  field.set_blocked(kDoors[0].min, kDoors[0].max, true);  // the door closes
  EXPECT_EQ(field.distance({10, 8}), 0.0);
  EXPECT_LT(field.distance({9.2, 8}), 0.3);
}

TEST(NavMesh, BuildIsDeterministic) {
  const NavMesh a = deck();
  const NavMesh b = deck();
  EXPECT_EQ(a.polygon_count(), b.polygon_count());
  const auto pa = a.find_path(kFrom, kTo);
  const auto pb = b.find_path(kFrom, kTo);
  ASSERT_TRUE(pa && pb);
  expect_same_path(*pa, *pb, 0.0 + 1e-12);
  const auto pa2 = a.find_path(kFrom, kTo);
  ASSERT_TRUE(pa2);
  expect_same_path(*pa, *pa2, 1e-12);
}

TEST(NavMesh, MovedMeshStillPlans) {
  NavMesh a = deck();
  NavMesh b = std::move(a);
  EXPECT_TRUE(b.find_path(kFrom, kTo).has_value());
  NavMesh c = deck();
  c = std::move(b);
  EXPECT_TRUE(c.find_path(kFrom, kTo).has_value());
}

TEST(NavMesh, CacheRoundTrips) {
  const TriangleMesh tris = load_mesh(kDeckFile);
  const NavMeshParams params;
  const std::uint64_t key = NavMesh::cache_key(tris, params, kDoors);
  NavMesh built = NavMesh::build(tris, params, kDoors);
  const fs::path file = scratch("cache") / "sub" / "deck.navmesh";
  // Saved with the door closed: the open state is not part of the cache.
  built.set_door_open("gap", false);
  built.save(file);
  built.set_door_open("gap", true);
  ASSERT_TRUE(fs::exists(file));
  for (const auto& entry : fs::directory_iterator(file.parent_path()))
    EXPECT_EQ(entry.path().filename(), "deck.navmesh") << "temporary file left behind";

  auto loaded = NavMesh::load(file, key);
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(loaded->polygon_count(), built.polygon_count());
  EXPECT_TRUE(loaded->door_open("gap"));
  const auto a = built.find_path(kFrom, kTo);
  const auto b = loaded->find_path(kFrom, kTo);
  ASSERT_TRUE(a && b);
  expect_same_path(*a, *b, 1e-12);
  loaded->set_door_open("gap", false);
  EXPECT_FALSE(loaded->find_path(kFrom, kTo).has_value());
  EXPECT_EQ(loaded->params().agent_radius, params.agent_radius);
}

TEST(NavMesh, StaleOrCorruptCacheGivesNullopt) {
  const TriangleMesh tris = load_mesh(kDeckFile);
  const NavMeshParams params;
  const std::uint64_t key = NavMesh::cache_key(tris, params, kDoors);
  const fs::path dir = scratch("stale");
  const fs::path file = dir / "deck.navmesh";
  NavMesh::build(tris, params, kDoors).save(file);

  // Any change of input changes the key.
  NavMeshParams finer = params;
  finer.cell_size = 0.05;
  TriangleMesh moved = tris;
  moved.vertices[0].x() += 1e-9;
  std::vector<DoorZone> renamed = kDoors;
  renamed[0].name = "other";
  for (std::uint64_t other :
       {NavMesh::cache_key(tris, finer, kDoors), NavMesh::cache_key(moved, params, kDoors),
        NavMesh::cache_key(tris, params, renamed), NavMesh::cache_key(tris, params, {})}) {
    EXPECT_NE(other, key);
    EXPECT_FALSE(NavMesh::load(file, other).has_value());
  }
  EXPECT_EQ(NavMesh::cache_key(load_mesh(kDeckFile), params, kDoors), key);
  EXPECT_FALSE(NavMesh::load(dir / "missing.navmesh", key).has_value());

  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 200u);
  const auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(dir / name, std::ios::binary) << content;
    return dir / name;
  };
  std::string flipped = bytes;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  EXPECT_FALSE(NavMesh::load(write("flipped", flipped), key).has_value());
  EXPECT_FALSE(NavMesh::load(write("truncated", bytes.substr(0, bytes.size() - 9)), key));
  EXPECT_FALSE(NavMesh::load(write("short", bytes.substr(0, 10)), key));
  EXPECT_FALSE(NavMesh::load(write("empty", ""), key));
  EXPECT_FALSE(NavMesh::load(write("garbage", std::string(4096, 'x')), key));
  EXPECT_TRUE(NavMesh::load(write("copy", bytes), key).has_value());
}

TEST(NavMesh, YUpObjGivesTheSamePath) {
  const TriangleMesh z_up = load_mesh(kDeckFile);
  const fs::path file = scratch("yup") / "deck-yup.obj";
  write_obj(file, z_up, true);
  const NavMesh a = NavMesh::build(z_up, NavMeshParams{}, kDoors);
  const NavMesh b = NavMesh::build(load_mesh(file, 1.0, UpAxis::Y), NavMeshParams{}, kDoors);
  const auto pa = a.find_path(kFrom, kTo);
  const auto pb = b.find_path(kFrom, kTo);
  ASSERT_TRUE(pa && pb);
  expect_same_path(*pa, *pb, 1e-4);
}

TEST(NavMesh, ScaledFileGivesTheSamePath) {
  const TriangleMesh metres = load_mesh(kDeckFile);
  TriangleMesh mm = metres;
  for (Vec3& v : mm.vertices) v *= 1000.0;
  const fs::path file = scratch("mm") / "deck-mm.obj";
  write_obj(file, mm, false);
  const auto pa = NavMesh::build(metres, NavMeshParams{}, kDoors).find_path(kFrom, kTo);
  const auto pb =
      NavMesh::build(load_mesh(file, 0.001), NavMeshParams{}, kDoors).find_path(kFrom, kTo);
  ASSERT_TRUE(pa && pb);
  expect_same_path(*pa, *pb, 1e-4);
}

TEST(NavMesh, BadInputThrows) {
  TriangleMesh walls_only;
  walls_only.vertices = {{0, 0, 0}, {10, 0, 0}, {10, 0, 2}, {0, 0, 2}};
  walls_only.triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_THROW(NavMesh::build(walls_only, NavMeshParams{}, {}), std::runtime_error);
  EXPECT_THROW(NavMesh::build(TriangleMesh{}, NavMeshParams{}, {}), std::runtime_error);

  const TriangleMesh tris = load_mesh(kDeckFile);
  NavMeshParams bad;
  bad.cell_size = 0.0;
  EXPECT_THROW(NavMesh::build(tris, bad, kDoors), std::invalid_argument);
  TriangleMesh broken = tris;
  broken.triangles.push_back({0, 1, 99});
  EXPECT_THROW(NavMesh::build(broken, NavMeshParams{}, kDoors), std::invalid_argument);
  const std::vector<DoorZone> twice{kDoors[0], kDoors[0]};
  EXPECT_THROW(NavMesh::build(tris, NavMeshParams{}, twice), std::invalid_argument);
}

// A 160 m x 26 m deck like a ferry's cabin deck: a 3 m corridor along the centre line
// (y in [11.5, 14.5]) and 40 cabins 4 m wide on either side, each with a 0.9 m door onto the
// corridor: 80 doors, more than Recast's 62 spare area ids, so ids are reused.
TEST(NavMesh, LargeCabinDeckBuildAndQueryTimes) {
  TriangleMesh m;
  const auto quad = [&](Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {a, b, c, d});
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  };
  const auto wall = [&](Vec2 a, Vec2 b) {
    quad({a.x(), a.y(), 0}, {b.x(), b.y(), 0}, {b.x(), b.y(), 2}, {a.x(), a.y(), 2});
  };
  quad({0, 0, 0}, {160, 0, 0}, {160, 26, 0}, {0, 26, 0});
  std::vector<DoorZone> doors;
  for (int k = 0; k < 40; ++k) {
    const double x = 4.0 * k;
    if (k > 0) {
      wall({x, 0}, {x, 11.5});
      wall({x, 14.5}, {x, 26});
    }
    for (const double y : {11.5, 14.5}) {
      wall({x, y}, {x + 1.55, y});
      wall({x + 2.45, y}, {x + 4, y});
      doors.push_back({"cabin" + std::to_string(k) + (y < 13 ? "s" : "p"),
                       {x + 1.55, y - 0.5},
                       {x + 2.45, y + 0.5}});
    }
  }
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  NavMesh mesh = NavMesh::build(m, NavMeshParams{}, doors);
  const double build_s = std::chrono::duration<double>(clock::now() - t0).count();

  const Vec3 stern_cabin{2, 4, 0};   // cabin 0, starboard
  const Vec3 bow_cabin{158, 22, 0};  // cabin 39, port
  const auto path = mesh.find_path(stern_cabin, bow_cabin);
  ASSERT_TRUE(path.has_value());
  EXPECT_GT(plan_length(*path), 156.0);
  EXPECT_LT(plan_length(*path), 156.0 + 2 * 10.0);
  constexpr int kQueries = 200;
  const auto t1 = clock::now();
  std::size_t corners = 0;
  for (int i = 0; i < kQueries; ++i) corners += mesh.find_path(stern_cabin, bow_cabin)->size();
  const double query_s = std::chrono::duration<double>(clock::now() - t1).count() / kQueries;
  EXPECT_EQ(corners, kQueries * path->size());

  // Each door closes on its own, also cabin0s (door 0) and cabin31s (door 62), which share
  // Recast area id 1.
  const Vec3 cabin31s{126, 4, 0};
  ASSERT_TRUE(mesh.find_path(stern_cabin, cabin31s).has_value());
  mesh.set_door_open("cabin0s", false);
  EXPECT_FALSE(mesh.find_path(stern_cabin, bow_cabin).has_value());
  EXPECT_TRUE(mesh.find_path({6, 4, 0}, cabin31s).has_value());
  mesh.set_door_open("cabin0s", true);
  mesh.set_door_open("cabin31s", false);
  EXPECT_TRUE(mesh.find_path(stern_cabin, bow_cabin).has_value());
  EXPECT_FALSE(mesh.find_path(stern_cabin, cabin31s).has_value());
  mesh.set_door_open("cabin31s", true);
  mesh.set_door_open("cabin39p", false);
  EXPECT_FALSE(mesh.find_path(stern_cabin, bow_cabin).has_value());
  mesh.set_door_open("cabin39p", true);
  EXPECT_TRUE(mesh.find_path(stern_cabin, bow_cabin).has_value());
  std::cout << "160 m x 26 m cabin deck at 0.1 m (" << m.triangles.size() << " triangles, "
            << doors.size() << " doors): build " << build_s * 1e3 << " ms, " << mesh.polygon_count()
            << " polygons; cabin-to-cabin find_path " << query_s * 1e6 << " us (" << path->size()
            << " corners, " << plan_length(*path) << " m)\n";
}
