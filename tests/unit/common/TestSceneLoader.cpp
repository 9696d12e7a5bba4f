#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/scene/SceneError.hpp"
#include "common/scene/SceneLoader.hpp"

namespace fs = std::filesystem;
using velos::scene::InputError;
using velos::scene::load_scene;

namespace {

const char* kValid = R"(velos_scene: 1
name: box
simulation: {dt: 0.05, duration: 60, seed: 3}
geometry:
  decks:
    - {id: 1, mesh: floor.obj, z: 0}
topology:
  points:
    A: {deck: 1, at: [2, 5]}
    C: {deck: 1, at: [18, 5]}
minds:
  default:
    behaviours:
      - {kind: path_following, weight: 1.0, distance: 1.5}
populations:
  - {name: g, count: 4, start: A, spread: 1.5, target: C, speed: {min: 1.0, max: 1.2}}
cases:
  slow:
    simulation: {dt: 0.025}
    populations:
      - {name: g, count: 2, start: A, target: C, speed: {min: 0.5, max: 0.6}}
)";

fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("velos-scene-" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << text;
  std::ofstream(dir / "floor.obj") << "v 0 0 0\nv 20 0 0\nv 20 10 0\nv 0 10 0\nf 1 2 3 4\n";
  return dir;
}

// Loads `text` expecting an InputError; returns it.
InputError load_error(const std::string& name, const std::string& text) {
  try {
    load_scene(write_scene(name, text));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for scene " << name;
  return InputError("", 0, 0, "", "");
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(SceneLoader, LoadsAValidSceneFromItsFolder) {
  const auto s = load_scene(write_scene("valid", kValid));
  EXPECT_EQ(s.name, "box");
  EXPECT_DOUBLE_EQ(s.dt, 0.05);
  EXPECT_EQ(s.seed, 3u);
  ASSERT_EQ(s.populations.size(), 1u);
  EXPECT_EQ(s.populations[0].count, 4);
  EXPECT_EQ(s.case_names, (std::vector<std::string>{"slow"}));
}

TEST(SceneLoader, CaseOverridesMergeMapsAndReplaceLists) {
  const auto s = load_scene(write_scene("case", kValid), "slow");
  EXPECT_DOUBLE_EQ(s.dt, 0.025);
  EXPECT_DOUBLE_EQ(s.duration, 60.0);  // merged, not replaced
  EXPECT_EQ(s.populations.at(0).count, 2);
  EXPECT_EQ(s.case_name, "slow");
}

TEST(SceneLoader, UnknownKeyNamesLineAndColumn) {
  const auto e = load_error("unknown", replaced(kValid, "    A: {deck: 1, at: [2, 5]}", "    A: {deck: 1, at: [2, 5], z: 3}"));
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(e.column(), 30);
  EXPECT_NE(std::string(e.what()).find("unknown key 'z'"), std::string::npos) << e.what();
}

TEST(SceneLoader, WrongTypeIsReportedWithExpectation) {
  const auto e = load_error("type", replaced(kValid, "dt: 0.05", "dt: fast"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("expected a finite number"), std::string::npos) << e.what();
}

TEST(SceneLoader, PointOnAnUnknownDeckIsRejected) {
  const auto e = load_error("deck", replaced(kValid, "C: {deck: 1, at: [18, 5]}", "C: {deck: 2, at: [18, 5]}"));
  EXPECT_EQ(e.line(), 10);
  EXPECT_NE(std::string(e.what()).find("is not a deck of the geometry"), std::string::npos) << e.what();
}

TEST(SceneLoader, MissingMeshFileIsRejectedAtItsLine) {
  const auto e = load_error("mesh", replaced(kValid, "mesh: floor.obj", "mesh: nowhere.obj"));
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(std::string(e.what()).find("'nowhere.obj' does not exist"), std::string::npos) << e.what();
}

TEST(SceneLoader, SetOverridesByPathAndNamesTheOverrideInErrors) {
  const auto s = load_scene(write_scene("set", kValid), "", {"dt=0.01", "populations.0.count=7"});
  EXPECT_DOUBLE_EQ(s.dt, 0.01);
  EXPECT_EQ(s.populations.at(0).count, 7);
  try {
    load_scene(write_scene("set", kValid), "", {"simulation.dt=fast"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set simulation.dt=fast: simulation.dt is 'fast'"), std::string::npos) << e.what();
  }
}

TEST(SceneLoader, UnknownTargetAndUnknownCaseAreRejected) {
  const auto e = load_error("target", replaced(kValid, "target: C, speed: {min: 1.0", "target: D, speed: {min: 1.0"));
  EXPECT_NE(std::string(e.what()).find("unknown point or area 'D'"), std::string::npos) << e.what();
  EXPECT_THROW(load_scene(write_scene("valid", kValid), "stormy"), InputError);
}

TEST(SceneLoader, MissingFileAndBrokenYaml) {
  EXPECT_THROW(load_scene("/nonexistent/velos/scene"), InputError);
  const auto e = load_error("yaml", "velos_scene: 1\nname: [unclosed\n");
  EXPECT_GT(e.line(), 0);
}

namespace {

// kValid with `lines` as the scene's cameras: "cameras:" on line 3, the first camera on line 4.
std::string with_cameras(const std::string& lines) { return replaced(kValid, "name: box\n", "name: box\ncameras:\n" + lines); }

constexpr const char* kGoodCamera = "  corner: {position: [0, 0, 3], target: [20, 10, 0]}\n";

bool says(const InputError& e, const std::string& text) { return std::string(e.what()).find(text) != std::string::npos; }

}  // namespace

TEST(SceneLoader, CamerasAreReadInOrderWithTheirValuesAndDefaults) {
  const auto s = load_scene(write_scene("cameras", with_cameras("  bridge: {position: [10, 5, 8], target: [12, 5, 0], fov_deg: 70, frame: ship}\n"
                                                                "  corner: {position: [0, 0, 3], target: [20, 10, 0]}\n"
                                                                "  dock: {position: [1, 2, 3], target: [4, 5, 6], frame: world}\n")));
  ASSERT_EQ(s.cameras.size(), 3u);
  const auto& bridge = s.cameras[0];
  EXPECT_EQ(bridge.name, "bridge");
  EXPECT_EQ(bridge.position, velos::Vec3(10, 5, 8));
  EXPECT_EQ(bridge.target, velos::Vec3(12, 5, 0));
  EXPECT_DOUBLE_EQ(bridge.fov_deg, 70.0);
  EXPECT_TRUE(bridge.ship_fixed);
  EXPECT_EQ(bridge.where.line, 4);

  const auto& corner = s.cameras[1];
  EXPECT_EQ(corner.name, "corner");
  EXPECT_EQ(corner.position, velos::Vec3(0, 0, 3));
  EXPECT_EQ(corner.target, velos::Vec3(20, 10, 0));
  EXPECT_DOUBLE_EQ(corner.fov_deg, 50.0);
  EXPECT_FALSE(corner.ship_fixed) << "world-fixed by default";
  EXPECT_EQ(corner.where.line, 5);

  EXPECT_EQ(s.cameras[2].name, "dock");
  EXPECT_FALSE(s.cameras[2].ship_fixed);
  EXPECT_EQ(s.cameras[2].where.line, 6);
}

TEST(SceneLoader, ASceneWithoutCamerasHasNone) {
  EXPECT_TRUE(load_scene(write_scene("no-cameras", kValid)).cameras.empty());
}

TEST(SceneLoader, CameraFieldOfViewBoundsAreAccepted) {
  const auto s = load_scene(write_scene("camera-fov-bounds", with_cameras("  narrow: {position: [0, 0, 3], target: [1, 0, 0], fov_deg: 5}\n"
                                                                          "  wide: {position: [0, 0, 3], target: [1, 0, 0], fov_deg: 150}\n")));
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_DOUBLE_EQ(s.cameras[0].fov_deg, 5.0);
  EXPECT_DOUBLE_EQ(s.cameras[1].fov_deg, 150.0);
}

TEST(SceneLoader, CameraNamedLikeABuiltInCameraIsRefusedAtItsName) {
  for (const char* name : {"overview", "top", "top:bridge", "ship", "follow", "follow-3", "followers"}) {
    SCOPED_TRACE(name);
    const auto e = load_error("camera-builtin", with_cameras(std::string(kGoodCamera) + "  " + name +
                                                             ": {position: [0, 0, 3], target: [1, 0, 0]}\n"));
    EXPECT_EQ(fs::path(e.file()).filename(), "scene.yaml");
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.column(), 3);
    EXPECT_TRUE(says(e, "camera name '" + std::string(name) + "' is a built-in camera's")) << e.what();
  }
  // Only the exact names, and top: and follow as prefixes, are the built-in cameras'.
  const auto s = load_scene(write_scene("camera-near-builtin", with_cameras("  topside: {position: [0, 0, 3], target: [1, 0, 0]}\n"
                                                                            "  my-follow: {position: [0, 0, 3], target: [1, 0, 0]}\n")));
  EXPECT_EQ(s.cameras.size(), 2u);
}

TEST(SceneLoader, CameraGivenTwiceIsRefusedAtTheSecond) {
  const auto e = load_error("camera-twice", with_cameras(std::string(kGoodCamera) + "  a: {position: [0, 0, 3], target: [1, 0, 0]}\n"
                                                                                  "  a: {position: [0, 0, 4], target: [1, 0, 0]}\n"));
  EXPECT_EQ(e.line(), 6);
  EXPECT_TRUE(says(e, "camera a given twice")) << e.what();
}

TEST(SceneLoader, UnknownCameraKeyIsRefusedAtTheKey) {
  const auto e = load_error("camera-key", with_cameras(std::string(kGoodCamera) + "  c: {position: [0, 0, 3], target: [1, 0, 0], zoom: 2}\n"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.column(), 47);
  EXPECT_TRUE(says(e, "unknown key 'zoom' in camera c")) << e.what();
}

TEST(SceneLoader, UnknownCameraFrameIsRefusedAtItsValue) {
  const auto e = load_error("camera-frame", with_cameras(std::string(kGoodCamera) +
                                                         "  c:\n"
                                                         "    position: [0, 0, 3]\n"
                                                         "    target: [1, 0, 0]\n"
                                                         "    frame: body\n"));
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.column(), 12);
  EXPECT_TRUE(says(e, "unknown frame 'body'")) << e.what();
  EXPECT_TRUE(says(e, "world or ship")) << e.what();
}

TEST(SceneLoader, CameraLookingAtItsOwnPositionIsRefused) {
  const auto e = load_error("camera-target", with_cameras(std::string(kGoodCamera) + "  c: {position: [2, 3, 4], target: [2, 3, 4]}\n"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_TRUE(says(e, "camera c looks at its own position")) << e.what();
}

TEST(SceneLoader, CameraFieldOfViewOutOfRangeIsRefusedAtItsValue) {
  for (const char* fov : {"4.9", "150.5", "0", "-50"}) {
    SCOPED_TRACE(fov);
    const auto e = load_error("camera-fov", with_cameras(std::string(kGoodCamera) +
                                                         "  c:\n"
                                                         "    position: [0, 0, 3]\n"
                                                         "    target: [1, 0, 0]\n"
                                                         "    fov_deg: " + fov + "\n"));
    EXPECT_EQ(e.line(), 8);
    EXPECT_EQ(e.column(), 14);
    EXPECT_TRUE(says(e, "camera c fov_deg is " + std::string(fov) + ", out of range")) << e.what();
    EXPECT_TRUE(says(e, "[5, 150]")) << e.what();
  }
}

TEST(SceneLoader, CamerasThatAreNotAMappingAreRefused) {
  const auto e = load_error("camera-list", replaced(kValid, "name: box\n", "name: box\ncameras: [overview, top]\n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(says(e, "cameras is not a mapping")) << e.what();
}

TEST(SceneLoader, WallHeightIsReadAndDefaultsTo2_5) {
  EXPECT_DOUBLE_EQ(load_scene(write_scene("wall-default", kValid)).geometry.wall_height, 2.5);
  for (const double h : {0.1, 3.2, 20.0}) {
    const auto s = load_scene(write_scene("wall-height", replaced(kValid, "geometry:\n", "geometry:\n  wall_height: " + std::to_string(h) + "\n")));
    EXPECT_DOUBLE_EQ(s.geometry.wall_height, h);
  }
}

TEST(SceneLoader, WallHeightOutOfRangeIsRefusedAtItsLine) {
  for (const char* h : {"0.05", "0", "20.5", "-1"}) {
    SCOPED_TRACE(h);
    const auto e = load_error("wall-range", replaced(kValid, "geometry:\n", std::string("geometry:\n  wall_height: ") + h + "\n"));
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.column(), 16);
    EXPECT_TRUE(says(e, "geometry.wall_height is " + std::string(h) + ", out of range")) << e.what();
    EXPECT_TRUE(says(e, "[0.1, 20]")) << e.what();
  }
}
