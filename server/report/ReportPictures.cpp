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
#include "server/report/HazardReport.hpp"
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

Rgb hex_colour(const char* hex) {
  unsigned r = 0, g = 0, b = 0;
  std::sscanf(hex, "#%02x%02x%02x", &r, &g, &b);
  return Rgb{static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b)};
}

/// Where people were rerouted and cut off: deck,x_m,y_m,rerouted_per_run,cut_off_per_run rows.
struct EventCell {
  std::uint16_t deck;
  double x, y, rerouted, cut_off;
};
std::vector<EventCell> read_event_cells(const fs::path& file) {
  std::vector<EventCell> cells;
  std::ifstream f(file);
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    EventCell c{};
    unsigned deck = 0;
    if (std::sscanf(line.c_str(), "%u,%lf,%lf,%lf,%lf", &deck, &c.x, &c.y, &c.rerouted, &c.cut_off) == 5) {
      c.deck = static_cast<std::uint16_t>(deck);
      cells.push_back(c);
    }
  }
  return cells;
}

/// The hazard zones outlined in the colour of their worst state and named, the seconds lost to
/// their slowing as blue cells, and where people were rerouted (green rings) and cut off (black
/// crosses).
void draw_hazards(Image& im, render::Renderer& r, const render::DeckModel& model, const std::vector<ReportedZone>& zones,
                  const std::vector<Cell>& loss, const std::vector<EventCell>& events) {
  auto project = [&](unsigned deck, double x, double y) {
    const double z = model.deck_z.count(static_cast<std::uint16_t>(deck)) ? model.deck_z.at(static_cast<std::uint16_t>(deck)) : 0.0;
    return r.project(Vec3(x, y, z));
  };
  double max_loss = 0;
  for (const auto& c : loss) max_loss = std::max(max_loss, c.value);
  for (const auto& c : loss) {
    const auto a = project(c.deck, c.x, c.y), b = project(c.deck, c.x + 1, c.y + 1);
    if (!a || !b) continue;
    const double u = max_loss > 0 ? c.value / max_loss : 0;
    const Rgb blue{static_cast<std::uint8_t>(std::lround(222 - 214 * u)), static_cast<std::uint8_t>(std::lround(235 - 187 * u)),
                   static_cast<std::uint8_t>(std::lround(247 - 140 * u))};
    im.fill(static_cast<int>(std::min(a->x(), b->x())), static_cast<int>(std::min(a->y(), b->y())),
            static_cast<int>(std::ceil(std::max(a->x(), b->x()))), static_cast<int>(std::ceil(std::max(a->y(), b->y()))), blue, 0.85);
  }
  render::TextPainter text(std::max(12, im.height / 45));
  for (const auto& z : zones) {
    const auto a = project(z.deck, z.x_min, z.y_min), b = project(z.deck, z.x_max, z.y_max);
    if (!a || !b) continue;
    const int x0 = static_cast<int>(std::min(a->x(), b->x())), x1 = static_cast<int>(std::ceil(std::max(a->x(), b->x())));
    const int y0 = static_cast<int>(std::min(a->y(), b->y())), y1 = static_cast<int>(std::ceil(std::max(a->y(), b->y())));
    const Rgb colour = hex_colour(zone_colour(z.worst_state));
    if (z.outline.empty()) {
      im.fill(x0, y0, x1, y1, colour, 0.8);  // over the door the plan draws for it (green: open at t = 0)
      for (int w = 0; w < 3; ++w) {  // a 3 px outline
        im.fill(x0 - w, y0 - w, x1 + w, y0 - w + 1, colour, 1.0);
        im.fill(x0 - w, y1 + w - 1, x1 + w, y1 + w, colour, 1.0);
        im.fill(x0 - w, y0 - w, x0 - w + 1, y1 + w, colour, 1.0);
        im.fill(x1 + w - 1, y0 - w, x1 + w, y1 + w, colour, 1.0);
      }
    } else {  // the polygon filled and outlined, pixel by pixel in its bounds
      std::vector<Vec2> px;
      for (const auto& [x, y] : z.outline)
        if (const auto q = project(z.deck, x, y)) px.push_back(*q);
      if (px.size() != z.outline.size()) continue;
      for (int y = y0 - 2; y <= y1 + 2; ++y)
        for (int x = x0 - 2; x <= x1 + 2; ++x) {
          const Vec2 p(x + 0.5, y + 0.5);
          double edge = 1e9;
          for (std::size_t i = 0, j = px.size() - 1; i < px.size(); j = i++) {
            const Vec2 d = px[i] - px[j];
            const double t = std::clamp((p - px[j]).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
            edge = std::min(edge, (px[j] + t * d - p).norm());
          }
          if (edge < 1.5) im.blend(x, y, colour, 1.0);
          else if (nav::polygon_contains(px, p)) im.blend(x, y, colour, 0.8);
        }
    }
    const std::string label = z.name + " (" + z.worst_state +
                              (z.unavailable_from.empty() ? "" : " from " + z.unavailable_from.substr(0, z.unavailable_from.find('.') + 2) + " s") + ")";
    const int lx = x1 + 8, ly = (y0 + y1) / 2;  // beside the zone, on a light box
    im.fill(lx - 4, ly - text.line_height(), lx + text.width(label) + 4, ly + 6, Rgb{255, 255, 255}, 0.85);
    text.draw(im, lx, ly, label, colour);
  }
  double max_events = 0;
  for (const auto& e : events) max_events = std::max({max_events, e.rerouted, e.cut_off});
  for (const auto& e : events) {
    const auto a = project(e.deck, e.x, e.y), b = project(e.deck, e.x + 1, e.y + 1);
    if (!a || !b) continue;
    const Eigen::Vector2d centre = (*a + *b) / 2;
    const double cell_px = std::abs(b->x() - a->x());
    if (e.rerouted > 0) {
      const double radius = std::max(2.0, cell_px * 0.5 * std::sqrt(e.rerouted / std::max(max_events, 1e-9)));
      for (int y = static_cast<int>(centre.y() - radius - 2); y <= static_cast<int>(centre.y() + radius + 2); ++y)
        for (int x = static_cast<int>(centre.x() - radius - 2); x <= static_cast<int>(centre.x() + radius + 2); ++x)
          if (std::abs(std::hypot(x - centre.x(), y - centre.y()) - radius) < 1.0) im.blend(x, y, Rgb{26, 150, 65}, 0.95);
    }
    if (e.cut_off > 0) {
      const int arm = static_cast<int>(std::max(3.0, cell_px * 0.4));
      for (int k = -arm; k <= arm; ++k)
        for (int w = 0; w < 2; ++w) {
          im.blend(static_cast<int>(centre.x()) + k, static_cast<int>(centre.y()) + k + w, Rgb{0, 0, 0}, 1.0);
          im.blend(static_cast<int>(centre.x()) + k, static_cast<int>(centre.y()) - k + w, Rgb{0, 0, 0}, 1.0);
        }
    }
  }
  const int x0 = 10, y0 = im.height - 3 * text.line_height() - 20;
  im.fill(x0, y0, x0 + 520, im.height - 10, Rgb{255, 255, 255}, 0.85);
  text.draw(im, x0 + 8, y0 + text.line_height() + 2, "zones: red impassable, purple avoided (smoke), orange slowed", Rgb{20, 20, 20});
  char buf[160];
  std::snprintf(buf, sizeof buf, "blue cells: s lost to the zones per run (up to %.2f)", max_loss);
  text.draw(im, x0 + 8, y0 + 2 * text.line_height() + 4, buf, Rgb{20, 20, 20});
  text.draw(im, x0 + 8, y0 + 3 * text.line_height() + 6, "green rings: rerouted; black crosses: cut off", Rgb{20, 20, 20});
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
    const auto zones = read_reported_zones(case_dir);
    const bool hazard_seen = std::any_of(zones.begin(), zones.end(), [](const ReportedZone& z) { return z.worst_state != "passable"; });
    if (!loss.empty() || !miis.empty() || hazard_seen) {
      render::ViewState plan = tl.at(tl.begin());
      plan.bodies.clear();
      plan.labels.clear();
      plan.ship_rotation = plan.ship_translation = Vec3::Zero();
      Image im = r.render(plan, top.pose(model, plan, double(kWidth) / kHeight), false);
      if (!zones.empty())
        draw_hazards(im, r, model, zones, read_cells(case_dir / "hazard_loss_map.csv"), read_event_cells(case_dir / "hazard_event_map.csv"));
      if (!loss.empty() || !miis.empty()) draw_maps(im, r, model, loss, miis);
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
