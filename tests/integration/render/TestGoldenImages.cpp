// One picture per camera of a fixed state, compared with the golden images in
// tests/data/render/golden/. After a change that means to alter the pictures, look at them, then
// write them again with:
//   VELOS_UPDATE_GOLDEN=1 build/tests/test_render --gtest_filter='GoldenImages.*'
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "render/gl/Renderer.hpp"
#include "render/output/Image.hpp"
#include "tests/support/RenderScene.hpp"

using namespace velos;
using namespace velos::render;
namespace fs = std::filesystem;

namespace {

// llvmpipe is deterministic for one Mesa build; another build may round edges differently.
// Allowed: any channel off by up to 24 on 0.3% of the pixels (anti-aliased text and silhouette
// edges), and a mean difference under half a level. That catches a change of the geometry, a
// colour, a camera or the HUD (a tinted area of 0.6% of the picture fails it); where single
// bodies are drawn is the pixel tests' job (a body 1 m away changes 0.04% of a 320x180 overview).
constexpr int kChannelTolerance = 24;
constexpr double kOffPixelsShare = 0.003;
constexpr double kMeanTolerance = 0.5;

const fs::path kGolden = fs::path(VELOS_SOURCE_DIR) / "tests/data/render/golden";

class GoldenImages : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenImages, MatchesWithinTolerance) {
  const scene::Scene sc = scene::load_scene(test::write_render_scene("golden"));
  const DeckModel model = build_deck_model(sc);
  Renderer renderer(model, 320, 180);
  ViewState s = test::render_state();
  s.ship_rotation = Vec3(5.0 * M_PI / 180.0, 1.0 * M_PI / 180.0, 0.0);
  s.ship_translation = Vec3(0.0, 0.0, 0.4);
  s.blocked.push_back({1, Vec2(11, -4.5), Vec2(13, -2.5)});
  s.hud.hs = 4.0;
  s.hud.tp = 11.0;
  s.hud.heading = M_PI / 2;
  Camera camera(GetParam(), sc);
  const Image got = renderer.render(s, camera.pose(model, s, 320.0 / 180.0));
  std::string name = GetParam();
  for (char& c : name)
    if (c == ':') c = '-';
  const fs::path file = kGolden / (name + ".png");
  if (std::getenv("VELOS_UPDATE_GOLDEN")) {
    fs::create_directories(kGolden);
    write_png(got, file);
    GTEST_SKIP() << "wrote " << file;
  }
  ASSERT_TRUE(fs::exists(file)) << file << " is missing: VELOS_UPDATE_GOLDEN=1 writes it";
  const Image want = read_png(file);
  ASSERT_EQ(want.width, got.width);
  ASSERT_EQ(want.height, got.height);
  std::size_t off = 0;
  double sum = 0;
  for (std::size_t i = 0; i < got.rgb.size(); i += 3) {
    int worst = 0;
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(int(got.rgb[i + k]) - int(want.rgb[i + k]));
      worst = std::max(worst, d);
      sum += d;
    }
    off += worst > kChannelTolerance;
  }
  const double pixels = double(got.rgb.size() / 3);
  EXPECT_LE(double(off) / pixels, kOffPixelsShare) << off << " pixels differ by more than " << kChannelTolerance;
  EXPECT_LE(sum / double(got.rgb.size()), kMeanTolerance);
  if (HasFailure()) write_png(got, fs::temp_directory_path() / ("velos-golden-" + name + ".png"));
}

INSTANTIATE_TEST_SUITE_P(EveryCamera, GoldenImages,
                         ::testing::Values("overview", "top", "ship", "follow:ana", "aft-eye", "aft-eye-ship"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
