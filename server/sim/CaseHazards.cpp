#include "server/sim/CaseHazards.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace velos::server {

namespace fs = std::filesystem;

CaseHazards case_hazards(const scene::Scene& scene) {
  return {scene.hazards.zones, scene.hazards.changes.size(), !scene.hazards.flooding.empty()};
}

void write_case_hazards(const fs::path& file, const CaseHazards& h) {
  if (h.zones.empty() && !h.flooding) {
    fs::remove(file);
    return;
  }
  nlohmann::ordered_json j;
  j["zones"] = nlohmann::ordered_json::array();
  for (const auto& z : h.zones) {
    nlohmann::ordered_json zone = {{"name", z.name}, {"deck", z.deck}, {"min", {z.min.x(), z.min.y()}}, {"max", {z.max.x(), z.max.y()}}};
    if (!z.outline.empty()) {
      zone["outline"] = nlohmann::ordered_json::array();
      for (const Vec2& p : z.outline) zone["outline"].push_back({p.x(), p.y()});
    }
    j["zones"].push_back(std::move(zone));
  }
  j["timeline_rows"] = h.timeline_rows;
  j["flooding"] = h.flooding;
  std::ofstream f(file, std::ios::binary);
  f << j.dump(2) << '\n';
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

std::optional<CaseHazards> read_case_hazards(const fs::path& file) {
  if (!fs::exists(file)) return std::nullopt;
  std::ifstream f(file);
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    CaseHazards h;
    for (const auto& z : j.at("zones")) {
      scene::HazardZone zone;
      zone.name = z.at("name").get<std::string>();
      zone.deck = z.at("deck").get<std::uint16_t>();
      zone.min = Vec2(z.at("min").at(0).get<double>(), z.at("min").at(1).get<double>());
      zone.max = Vec2(z.at("max").at(0).get<double>(), z.at("max").at(1).get<double>());
      if (z.contains("outline"))
        for (const auto& p : z.at("outline")) zone.outline.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
      h.zones.push_back(std::move(zone));
    }
    h.timeline_rows = j.at("timeline_rows").get<std::size_t>();
    h.flooding = j.at("flooding").get<bool>();
    return h;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not a hazards description: " + e.what());
  }
}

}  // namespace velos::server
