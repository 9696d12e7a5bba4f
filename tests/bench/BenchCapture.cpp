// Frames per second of the renderer and of the whole capture (render, read back, HUD, H.264
// encode through ffmpeg) at 1280x720 on the ropax deck, through OSMesa's llvmpipe. Figures in
// docs/performance.md; run by hand: build/tests/velos-render-bench.
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "common/scene/SceneLoader.hpp"
#include "render/gl/Gl.hpp"
#include "render/gl/Renderer.hpp"
#include "render/output/VideoWriter.hpp"
#include "render/scene/Camera.hpp"

using namespace velos;
using namespace velos::render;

namespace {

constexpr int kW = 1280, kH = 720;

struct Fixture {
  scene::Scene scene = scene::load_scene(std::string(VELOS_SOURCE_DIR) + "/scenes/ropax-deck5", "tipping");
  DeckModel model = build_deck_model(scene);
  std::unique_ptr<Renderer> renderer = std::make_unique<Renderer>(model, kW, kH);
  Camera camera{"overview", scene};
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

/// `n` people spread over the deck (a rendering load, not a walk), a few interrupted and arrived,
/// the ship rolling.
ViewState crowd(const DeckModel& m, std::size_t n, std::uint64_t frame) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(m.bounds.min().x() + 0.5, m.bounds.max().x() - 0.5), uy(m.bounds.min().y() + 0.5, m.bounds.max().y() - 0.5);
  ViewState s;
  s.t = 0.04 * static_cast<double>(frame);
  s.ship_rotation = Vec3(0.1 * std::sin(s.t * 0.6), 0.02 * std::sin(s.t * 0.5), 0.0);
  s.bodies.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Body& b = s.bodies[i];
    b.id = static_cast<std::uint32_t>(i);
    b.deck = 5;
    b.at = Vec2(ux(rng) + 0.05 * std::sin(s.t + double(i)), uy(rng));
    b.group = static_cast<std::uint16_t>(i % 2);
    b.look = i % 17 == 0 ? BodyLook::Interrupted : i % 11 == 0 ? BodyLook::Arrived : BodyLook::Moving;
  }
  s.hud = {"ropax-deck5 / tipping", 4.0, 11.0, M_PI / 2, n / 11, n, 12, ""};
  return s;
}

void context(benchmark::State& st) {
  st.SetLabel(fixture().renderer->context().renderer() + ", " + fixture().renderer->context().version());
}

/// The GL part alone: draw and wait for it.
void BM_RenderFrame(benchmark::State& st) {
  Fixture& f = fixture();
  const auto n = static_cast<std::size_t>(st.range(0));
  std::uint64_t k = 0;
  for (auto _ : st) {
    const ViewState s = crowd(f.model, n, k++);
    f.renderer->draw(s, f.camera.pose(f.model, s, double(kW) / kH));
    glFinish();
  }
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  context(st);
}

/// A finished picture: drawn, read back (flipped to RGB), HUD drawn.
void BM_RenderPicture(benchmark::State& st) {
  Fixture& f = fixture();
  const auto n = static_cast<std::size_t>(st.range(0));
  std::uint64_t k = 0;
  for (auto _ : st) {
    const ViewState s = crowd(f.model, n, k++);
    benchmark::DoNotOptimize(f.renderer->render(s, f.camera.pose(f.model, s, double(kW) / kH)));
  }
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  context(st);
}

/// The whole capture: pictures into an H.264 MP4 through ffmpeg (veryfast, crf 23), which runs on
/// the other core.
void BM_CaptureToMp4(benchmark::State& st) {
  Fixture& f = fixture();
  const auto n = static_cast<std::size_t>(st.range(0));
  const auto file = std::filesystem::temp_directory_path() / ("velos-bench-" + std::to_string(getpid()) + ".mp4");
  auto sink = open_mp4(file, kW, kH, 25.0);
  std::uint64_t k = 0;
  for (auto _ : st) {
    const ViewState s = crowd(f.model, n, k++);
    sink->write(f.renderer->render(s, f.camera.pose(f.model, s, double(kW) / kH)));
  }
  sink->close();  // the encoder's tail is part of the cost
  std::filesystem::remove(file);
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  context(st);
}

}  // namespace

BENCHMARK(BM_RenderFrame)->Arg(0)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderPicture)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CaptureToMp4)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

BENCHMARK_MAIN();
