#include "tests/support/OpenDeckScene.hpp"

#include <cmath>
#include <fstream>

namespace velos::test {

namespace fs = std::filesystem;

std::filesystem::path write_open_deck_scene(const std::filesystem::path& dir, std::size_t n, double rate) {
  const double width = std::sqrt(static_cast<double>(n) / 2.0), length = 4.0 * width;
  fs::create_directories(dir);
  {
    std::ofstream obj(dir / "deck.obj");
    obj << "v 0 0 0\nv " << length << " 0 0\nv " << length << " " << width << " 0\nv 0 " << width << " 0\nf 1 2 3\nf 1 3 4\n";
  }
  std::ofstream y(dir / "scene.yaml");
  y << "velos_scene: 1\nname: gateway-bench-" << n << "\n"
    << "simulation: {dt: " << 1.0 / rate << ", duration: 3600, seed: 1, sample_interval: 1.0}\n"
    << "geometry:\n  units: m\n  up: z\n  navmesh: {cell_size: 0.3}\n  decks:\n    - {id: 1, name: Open deck, mesh: deck.obj, z: 0}\n"
    << "topology:\n  areas:\n"
    << "    - {name: aft, kind: room, deck: 1, polygon: [[1, 1], [" << length / 2 << ", 1], [" << length / 2 << ", " << width - 1
    << "], [1, " << width - 1 << "]]}\n"
    << "    - {name: fore, kind: assembly, deck: 1, polygon: [[" << length - 3 << ", 1], [" << length - 1 << ", 1], [" << length - 1
    << ", " << width - 1 << "], [" << length - 3 << ", " << width - 1 << "]]}\n"
    << "minds:\n  default:\n    relaxation_time: 0.5\n    arrival_radius: 1.0\n    behaviours:\n"
    << "      - {kind: path_following, weight: 1.0, distance: 1.5, radius: 1.5}\n"
    << "      - {kind: separation, weight: 0.5, radius: 0.6}\n"
    << "      - {kind: containment, weight: 1.0, radius: 0.3}\n"
    << "populations:\n  - {name: crowd, count: " << n << ", start: aft, target: fore, speed: {min: 0.4, max: 0.6}}\n"
    << "ship_motion: {source: none}\n";
  return dir / "scene.yaml";
}

}  // namespace velos::test
