// Facts of the pixels the renderer draws through a real OSMesa context: colours where the model
// says they must be, and the ship's motion as a world-fixed and a ship-fixed camera see it.
#include <cmath>

#include <gtest/gtest.h>

#include "render/gl/Renderer.hpp"
#include "render/scene/Camera.hpp"
#include "render/scene/DeckModel.hpp"
#include "tests/support/RenderScene.hpp"

using namespace velos;
using namespace velos::render;

namespace {

constexpr int kW = 640, kH = 360;
// One step of 8-bit rounding in the shader's output and one in the expectation.
constexpr int kColourTolerance = 3;

Rgb rgb(const palette::Colour& c) {
  return {static_cast<std::uint8_t>(std::lround(c[0] * 255)), static_cast<std::uint8_t>(std::lround(c[1] * 255)),
          static_cast<std::uint8_t>(std::lround(c[2] * 255))};
}

::testing::AssertionResult near(Rgb got, Rgb want, int tolerance = kColourTolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(got[k]) - int(want[k])) > tolerance)
      return ::testing::AssertionFailure() << "pixel (" << int(got[0]) << "," << int(got[1]) << "," << int(got[2]) << ") is not ("
                                           << int(want[0]) << "," << int(want[1]) << "," << int(want[2]) << ") within " << tolerance;
  return ::testing::AssertionSuccess();
}

/// Which colour of the palette a pixel shows, whatever the light on it: the colour c for which
/// some shade k c (k in the shader's 0.45..1) is nearest.
std::string colour_name(Rgb px) {
  const std::pair<const char*, palette::Colour> named[] = {
      {"sky", palette::kSky}, {"sea", palette::kSea}, {"hull", palette::kHull}, {"floor", palette::kFloor},
      {"wall", palette::kWall}, {"door-closed", palette::kDoorClosed}, {"door-open", palette::kDoorOpen},
      {"blocked", palette::kBlocked}, {"waiting", palette::kWaiting}, {"interrupted", palette::kInterrupted},
      {"arrived", palette::kArrived}, {"avatar", palette::kAvatar}, {"assembly", palette::kAssembly}, {"exit", palette::kExit}, {"group0", palette::kGroups[0]}, {"group1", palette::kGroups[1]}};
  std::string best;
  double best_err = 1e300;
  for (const auto& [name, c] : named)
    for (double k = 0.45; k <= 1.0001; k += 0.01) {
      double err = 0;
      for (int i = 0; i < 3; ++i) err += std::pow(px[i] - 255.0 * k * c[i], 2);
      if (err < best_err) best_err = err, best = name;
    }
  return best;
}

class RenderPixels : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = scene::load_scene(test::write_render_scene("pixels"));
    model_ = build_deck_model(scene_);
    renderer_ = std::make_unique<Renderer>(model_, kW, kH);
  }
  Image shot(const ViewState& s, const std::string& camera, bool overlay = false) {
    Camera c(camera, scene_);
    return renderer_->render(s, c.pose(model_, s, double(kW) / kH), overlay);
  }
  Rgb at(const Image& im, const Vec3& ship_point) {
    const auto p = renderer_->project(ship_point);
    EXPECT_TRUE(p.has_value());
    return im.at(static_cast<int>(p->x()), static_cast<int>(p->y()));
  }
  scene::Scene scene_;
  DeckModel model_;
  std::unique_ptr<Renderer> renderer_;
};

const Vec3 kUp = Vec3::UnitZ();

TEST_F(RenderPixels, FloorPlanGetsWalls) {
  ASSERT_EQ(model_.extruded_decks.size(), 1u);
  EXPECT_NEAR(model_.bounds.max().z(), test::kRenderDeckZ + 2.0, 1e-9);  // geometry.wall_height
}

TEST_F(RenderPixels, BackgroundAndDeckHaveTheirColours) {
  const ViewState s = test::render_state();
  const Image im = shot(s, "aft-eye");
  EXPECT_TRUE(near(im.at(kW / 2, 2), rgb(palette::kSky), 1)) << "the sky is the clear colour";
  const Image top = shot(s, "top");
  EXPECT_TRUE(near(at(top, {12.0, -4.0, test::kRenderDeckZ}), rgb(lit(palette::kFloor, kUp))));
  // Beyond the deck and its hull, from above: the sea.
  EXPECT_TRUE(near(top.at(1, kH / 2), rgb(lit(palette::kSea, kUp))));
}

TEST_F(RenderPixels, AgentHasItsColourAtItsPosition) {
  ViewState s = test::render_state();
  const Vec3 p{5.0, 0.0, test::kRenderDeckZ};  // body 0, population 0, walking
  Image top = shot(s, "top");
  EXPECT_EQ(colour_name(at(top, p)), "group0") << "walking: its population's colour";
  EXPECT_EQ(colour_name(at(top, {8.0, 2.0, test::kRenderDeckZ})), "group1");
  EXPECT_EQ(colour_name(at(top, {17.0, 3.0, test::kRenderDeckZ})), "arrived");
  EXPECT_EQ(colour_name(at(top, {3.0, -3.0, test::kRenderDeckZ})), "avatar");
  EXPECT_EQ(colour_name(at(top, {10.0, -2.0, test::kRenderDeckZ})), "interrupted");
  s.bodies[0].look = BodyLook::Interrupted;
  top = shot(s, "top");
  EXPECT_EQ(colour_name(at(top, p)), "interrupted") << "stopped by an MII: red";
  s.bodies[0].look = BodyLook::Waiting;
  EXPECT_EQ(colour_name(at(shot(s, "top"), p)), "waiting");
  // Moved: the colour moves with it, the floor comes back.
  s.bodies[0].at = Vec2(6.5, 1.0);
  top = shot(s, "top");
  EXPECT_TRUE(near(at(top, p), rgb(lit(palette::kFloor, kUp))));
  EXPECT_EQ(colour_name(at(top, {6.5, 1.0, test::kRenderDeckZ})), "waiting");
}

TEST_F(RenderPixels, ClosedDoorDiffersFromOpen) {
  ViewState s = test::render_state();
  const Vec3 door{14.15, 0.0, test::kRenderDeckZ};
  s.doors_open = {false};
  const Rgb closed = at(shot(s, "top"), door);
  s.doors_open = {true};
  const Rgb open = at(shot(s, "top"), door);
  EXPECT_TRUE(near(closed, rgb(lit(palette::kDoorClosed, kUp))));
  EXPECT_TRUE(near(open, rgb(lit(palette::kDoorOpen, kUp))));
  EXPECT_EQ(colour_name(closed), "door-closed");
  EXPECT_EQ(colour_name(open), "door-open");
}

TEST_F(RenderPixels, AssemblyStationIsTintedOnTheFloorNotBeyond) {
  ViewState s = test::render_state();
  s.bodies.clear();
  const Image top = shot(s, "top");
  EXPECT_TRUE(near(at(top, {16.5, -3.0, test::kRenderDeckZ}), rgb(lit(palette::kAssembly, kUp))));
  EXPECT_TRUE(near(at(top, {18.85, 3.0, test::kRenderDeckZ}), rgb(lit(palette::kAssembly, kUp))));
  // The polygon is not convex: its notch at the top (x 16..19, y 1..4 around x = 17.5) is floor.
  EXPECT_TRUE(near(at(top, {17.5, 3.0, test::kRenderDeckZ}), rgb(lit(palette::kFloor, kUp))));
  EXPECT_TRUE(near(at(top, {15.5, 0.0, test::kRenderDeckZ}), rgb(lit(palette::kFloor, kUp))));
}

TEST_F(RenderPixels, BlockedAreaIsDrawn) {
  ViewState s = test::render_state();
  const Vec3 inside{12.0, -3.5, test::kRenderDeckZ};
  EXPECT_TRUE(near(at(shot(s, "top"), inside), rgb(lit(palette::kFloor, kUp))));
  s.blocked.push_back({1, Vec2(11, -4.5), Vec2(13, -2.5)});
  EXPECT_TRUE(near(at(shot(s, "top"), inside), rgb(lit(palette::kBlocked, kUp))));
}

TEST_F(RenderPixels, HudIsDrawnAndOnlyThere) {
  ViewState s = test::render_state();
  s.labels.clear();
  const Image plain = shot(s, "overview", false);
  const Image hud = shot(s, "overview", true);
  int changed_in_corner = 0, white = 0;
  for (int y = 0; y < kH / 4; ++y)
    for (int x = 0; x < kW / 3; ++x) {
      changed_in_corner += plain.at(x, y) != hud.at(x, y);
      const Rgb c = hud.at(x, y);
      white += c[0] > 200 && c[1] > 200 && c[2] > 200;
    }
  EXPECT_GT(changed_in_corner, kW / 3 * kH / 4 / 2) << "the HUD's box covers the top-left corner";
  EXPECT_GT(white, 50) << "and has text in it";
  int changed_in_opposite = 0;
  for (int y = kH * 3 / 4; y < kH; ++y)
    for (int x = kW * 3 / 4; x < kW; ++x) changed_in_opposite += plain.at(x, y) != hud.at(x, y);
  EXPECT_EQ(changed_in_opposite, 0);
}

/// The row where the sky meets the sea in column x (the first non-sky pixel from the top).
double horizon_row(const Image& im, int x) {
  const Rgb sky = rgb(palette::kSky);
  for (int y = 0; y < im.height; ++y) {
    const Rgb c = im.at(x, y);
    if (std::abs(int(c[0]) - int(sky[0])) + std::abs(int(c[1]) - int(sky[1])) + std::abs(int(c[2]) - int(sky[2])) > 30) return y;
  }
  return im.height;
}

double horizon_tilt_deg(const Image& im) {
  const int x0 = im.width / 4, x1 = im.width * 3 / 4;
  return std::atan2(horizon_row(im, x0) - horizon_row(im, x1), double(x1 - x0)) * 180.0 / M_PI;
}

TEST_F(RenderPixels, ShipFixedCameraSeesTheHorizonTiltByTheRoll) {
  ViewState s = test::render_state();
  const double roll_deg = 8.0;
  s.ship_rotation = Vec3(roll_deg * M_PI / 180.0, 0.0, 0.0);
  const Image world = shot(s, "aft-eye");
  const Image ship = shot(s, "aft-eye-ship");
  // One pixel of the row over half the width is 0.18 degrees.
  EXPECT_NEAR(horizon_tilt_deg(world), 0.0, 0.4) << "a world-fixed camera keeps the horizon level";
  EXPECT_NEAR(std::abs(horizon_tilt_deg(ship)), roll_deg, 0.5) << "a ship-fixed camera rolls with the ship";
  s.ship_rotation = Vec3::Zero();
  EXPECT_NEAR(horizon_tilt_deg(shot(s, "aft-eye-ship")), 0.0, 0.4);
  // The world-fixed camera sees the ship roll instead: the deck's edge is tilted by the roll.
}

TEST_F(RenderPixels, WorldFixedCameraSeesTheShipRoll) {
  ViewState s = test::render_state();
  const Vec3 starboard_edge{10.0, -4.9, test::kRenderDeckZ};
  const Vec3 port_edge{10.0, 4.9, test::kRenderDeckZ};
  Camera cam("aft-eye", scene_);
  renderer_->render(s, cam.pose(model_, s, double(kW) / kH), false);
  const auto level_s = *renderer_->project(starboard_edge), level_p = *renderer_->project(port_edge);
  const double roll = 8.0 * M_PI / 180.0;
  s.ship_rotation = Vec3(roll, 0.0, 0.0);
  renderer_->render(s, cam.pose(model_, s, double(kW) / kH), false);
  const auto rolled_s = *renderer_->project(starboard_edge), rolled_p = *renderer_->project(port_edge);
  EXPECT_NEAR(level_s.y(), level_p.y(), 0.5);
  // Positive roll lifts port (y) and dips starboard (-y), right-handed about x forward.
  EXPECT_LT(rolled_p.y(), rolled_s.y() - 2.0);
}

TEST_F(RenderPixels, UnknownCameraIsRefusedWithTheValidNames) {
  try {
    Camera c("sideways", scene_);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("aft-eye"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("overview"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Camera("top:9", scene_), std::invalid_argument);
}

TEST_F(RenderPixels, FollowCameraIsAtTheAvatarsEyes) {
  const ViewState s = test::render_state();
  Camera c("follow:ana", scene_);
  const CameraPose p = c.pose(model_, s, 16.0 / 9);
  EXPECT_TRUE(p.ship_fixed);
  EXPECT_NEAR(p.eye.z(), test::kRenderDeckZ + 1.65, 1e-9);
  EXPECT_NEAR((p.eye.head<2>() - Vec2(3, -3)).norm(), model_.body_radius + 0.05, 1e-9);
  const Vec2 look = (p.target - p.eye).head<2>().normalized();
  EXPECT_NEAR(std::atan2(look.y(), look.x()), 0.3, 1e-9) << "facing its heading";
  Camera by_id("follow:4", scene_);
  EXPECT_NEAR((by_id.pose(model_, s, 16.0 / 9).eye - p.eye).norm(), 0.0, 1e-9);
  // Standing still, it keeps facing where it walked.
  ViewState still = s;
  still.bodies[4].speed = 0.0;
  still.bodies[4].heading = 0.0;
  const Vec2 kept = (c.pose(model_, still, 16.0 / 9).target - p.eye).head<2>().normalized();
  EXPECT_NEAR(std::atan2(kept.y(), kept.x()), 0.3, 1e-9);
}

}  // namespace
