#include "server/report/ReportPictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "common/nav/Polygon.hpp"
#include "render/gl/Renderer.hpp"
#include "render/output/VideoWriter.hpp"
#include "render/scene/Camera.hpp"
#include "render/timeline/Capture.hpp"
#include "render/timeline/SourceFiles.hpp"

namespace velos::server {

namespace fs = std::filesystem;
using render::Image;
using render::Rgb;

namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kVideoWidth = 960, kVideoHeight = 540;
constexpr double kVideoFps = 25.0;

struct Cell {
  std::uint16_t deck;
  double x, y;  ///< the cell's low corner, m (cells of 1 m)
  double value;
};

/// deck,x_m,y_m,value rows of the batch's maps (CaseOutputs.cpp).
std::vector<Cell> read_cells(const fs::path& file) {
  std::vector<Cell> cells;
  std::ifstream f(file);
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    Cell c{};
    unsigned deck = 0;
    if (std::sscanf(line.c_str(), "%u,%lf,%lf,%lf", &deck, &c.x, &c.y, &c.value) == 4 && c.value > 0) {
      c.deck = static_cast<std::uint16_t>(deck);
      cells.push_back(c);
    }
  }
  return cells;
}

/// The peak density of a run: persons per m^2 in its measurement areas (or in 2 m cells where
/// the scene has none), over every sample.
struct Peak {
  double t{0}, density{-1};
  std::string where;
};

Peak peak_density(const scene::Scene& sc, const render::Timeline& tl) {
  std::vector<const nav::Area*> areas;
  for (const auto& a : sc.topology.areas)
    if (a.kind == nav::AreaKind::Measurement && std::abs(nav::polygon_area(a.polygon)) > 1e-6) areas.push_back(&a);
  Peak best;
  for (std::size_t i = 0; i < tl.samples(); ++i) {
    const render::Sample& s = tl.sample(i);
    auto consider = [&](double density, const std::string& where) {
      if (density > best.density) best = {s.t, density, where};
    };
    if (!areas.empty()) {
      for (const auto* a : areas) {
        int n = 0;
        for (const auto& ag : s.agents)
          if (ag.deck == a->deck && ag.status != render::sample_status::kRemoved && ag.status != render::sample_status::kArrived &&
              nav::polygon_contains(a->polygon, Vec2(ag.x, ag.y)))
            ++n;
        consider(n / std::abs(nav::polygon_area(a->polygon)), a->name);
      }
    } else {
      std::map<std::tuple<int, long, long>, int> cells;
      for (const auto& ag : s.agents)
        if (ag.status != render::sample_status::kRemoved && ag.status != render::sample_status::kArrived)
          ++cells[{ag.deck, std::lround(std::floor(ag.x / 2)), std::lround(std::floor(ag.y / 2))}];
      for (const auto& [k, n] : cells) consider(n / 4.0, "a 2 m x 2 m cell");
    }
  }
  return best;
}

/// Light yellow to dark red, as the gnuplot maps of the report.
Rgb ramp(double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double a[3] = {255, 245, 235}, b[3] = {253, 141, 60}, c[3] = {127, 39, 4};
  Rgb out;
  for (int k = 0; k < 3; ++k) {
    const double v = u < 0.5 ? a[k] + (b[k] - a[k]) * u * 2 : b[k] + (c[k] - b[k]) * (u - 0.5) * 2;
    out[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(std::lround(v));
  }
  return out;
}

/// The 1 m cells of the lost-time map filled over the plan, the MII map as rings scaled by the
/// square root of the count, and a legend.
void draw_maps(Image& im, render::Renderer& r, const render::DeckModel& model, const std::vector<Cell>& loss, const std::vector<Cell>& miis) {
  double max_loss = 0, max_mii = 0;
  for (const auto& c : loss) max_loss = std::max(max_loss, c.value);
  for (const auto& c : miis) max_mii = std::max(max_mii, c.value);
  auto corners = [&](const Cell& c) {
    const double z = model.deck_z.count(c.deck) ? model.deck_z.at(c.deck) : 0.0;
    const auto a = r.project(Vec3(c.x, c.y, z)), b = r.project(Vec3(c.x + 1, c.y + 1, z));
    return std::make_pair(a, b);
  };
  for (const auto& c : loss) {
    const auto [a, b] = corners(c);
    if (!a || !b) continue;
    im.fill(static_cast<int>(std::min(a->x(), b->x())), static_cast<int>(std::min(a->y(), b->y())),
            static_cast<int>(std::ceil(std::max(a->x(), b->x()))), static_cast<int>(std::ceil(std::max(a->y(), b->y()))),
            ramp(max_loss > 0 ? c.value / max_loss : 0), 0.85);
  }
  for (const auto& c : miis) {
    const auto [a, b] = corners(c);
    if (!a || !b) continue;
    const Eigen::Vector2d centre = (*a + *b) / 2;
    const double cell_px = std::abs(b->x() - a->x());
    const double radius = std::max(2.0, cell_px * 0.5 * std::sqrt(c.value / std::max(max_mii, 1e-9)));
    for (int y = static_cast<int>(centre.y() - radius - 2); y <= static_cast<int>(centre.y() + radius + 2); ++y)
      for (int x = static_cast<int>(centre.x() - radius - 2); x <= static_cast<int>(centre.x() + radius + 2); ++x) {
        const double d = std::hypot(x - centre.x(), y - centre.y());
        if (std::abs(d - radius) < 1.0) im.blend(x, y, Rgb{0, 0, 0}, 0.9);
      }
  }
  // Legend: the ramp with its range, and the rings.
  render::TextPainter text(std::max(12, im.height / 40));
  const int x0 = im.width - 330, y0 = im.height - 70;
  im.fill(x0 - 10, y0 - text.line_height() - 10, im.width - 10, im.height - 10, Rgb{255, 255, 255}, 0.85);
  for (int i = 0; i < 200; ++i) im.fill(x0 + i, y0, x0 + i + 1, y0 + 14, ramp(i / 199.0), 1.0);
  char buf[128];
  std::snprintf(buf, sizeof buf, "s lost per run, 1 m cells: 0 .. %.2f", max_loss);
  text.draw(im, x0, y0 - 6, buf, Rgb{20, 20, 20});
  std::snprintf(buf, sizeof buf, "rings: MIIs per run (largest %.2f)", max_mii);
  text.draw(im, x0, y0 + 14 + text.line_height(), buf, Rgb{20, 20, 20});
}

}  // namespace

CasePictures draw_case_pictures(const fs::path& run, const fs::path& case_dir, const fs::path& out, const std::string& name, bool video) {
  const render::LoadedSource src = render::load_source(run);
  const render::Timeline& tl = *src.timeline;
  const render::DeckModel model = render::build_deck_model(src.scene);
  CasePictures pics;
  {
    render::Renderer r(model, kWidth, kHeight);
    const Peak peak = peak_density(src.scene, tl);
    pics.peak_t = peak.t;
    pics.peak_density = std::max(0.0, peak.density);
    pics.peak_area = peak.where;
    render::ViewState state = tl.at(peak.t);
    // The plan: a density is a plan's figure, and no cabin wall hides a corridor's crowd.
    render::Camera top("top", src.scene);
    pics.still = "still_" + name + ".png";
    render::write_png(r.render(state, top.pose(model, state, double(kWidth) / kHeight)), out / pics.still);

    const auto loss = read_cells(case_dir / "loss_map.csv"), miis = read_cells(case_dir / "mii_map.csv");
    if (!loss.empty() || !miis.empty()) {
      render::ViewState plan = tl.at(tl.begin());
      plan.bodies.clear();
      plan.labels.clear();
      plan.ship_rotation = plan.ship_translation = Vec3::Zero();
      Image im = r.render(plan, top.pose(model, plan, double(kWidth) / kHeight), false);
      draw_maps(im, r, model, loss, miis);
      pics.heat_map = "heat_" + name + ".png";
      render::write_png(im, out / pics.heat_map);
    }
  }
  if (video) {
    render::Renderer r(model, kVideoWidth, kVideoHeight);
    render::Camera overview("overview", src.scene);
    pics.video = "run_" + name + ".mp4";
    auto sink = render::open_mp4(out / pics.video, kVideoWidth, kVideoHeight, kVideoFps);
    render::FramePlan plan;
    plan.fps = kVideoFps;
    render::capture(r, model, render::states_of(tl), overview, plan, *sink);
    sink->close();
  }
  return pics;
}

}  // namespace velos::server
