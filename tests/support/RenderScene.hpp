#pragma once
/// A small scene for the renderer's tests: one deck 20 m x 10 m whose mesh is a floor plan (so
/// its walls are extruded), floor 3 m above the waterline, one door, a declared camera; and a
/// state of it with a few people at known places.
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "common/scene/SceneLoader.hpp"
#include "render/scene/ViewState.hpp"

namespace velos::test {

inline constexpr double kRenderDeckZ = 3.0;  // m

inline std::filesystem::path write_render_scene(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("velos-render-" + name + "-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "deck.obj") << "v 0 -5 3\nv 20 -5 3\nv 20 5 3\nv 0 5 3\nf 1 2 3 4\n";
  std::ofstream(dir / "scene.yaml") << R"(velos_scene: 1
name: render-test
geometry:
  wall_height: 2.0
  decks:
    - {id: 1, mesh: deck.obj, z: 3}
topology:
  points:
    A: {deck: 1, at: [2, 0]}
    C: {deck: 1, at: [18, 0]}
  areas:
    - {name: muster, kind: assembly, deck: 1, polygon: [[16, -4], [19, -4], [19, 4], [17.5, 0], [16, 4]]}
  doors:
    - {name: d1, deck: 1, min: [14, -1], max: [14.3, 1], open: false}
minds:
  default:
    behaviours:
      - {kind: seek, weight: 1.0}
populations:
  - {name: g, count: 2, start: A, spread: 1.0, target: C, speed: {min: 1.0, max: 1.2}}
  - {name: h, count: 2, start: A, spread: 1.0, target: C, speed: {min: 1.0, max: 1.2}}
cameras:
  aft-eye: {position: [-30, 0, 20], target: [100, 0, 20], fov_deg: 50, frame: world}
  aft-eye-ship: {position: [-30, 0, 20], target: [100, 0, 20], fov_deg: 50, frame: ship}
)";
  return dir / "scene.yaml";
}

/// People at known places: a walker of each population, one interrupted, one arrived, an avatar.
inline render::ViewState render_state() {
  render::ViewState s;
  s.t = 12.5;
  auto body = [](std::uint32_t id, double x, double y, render::BodyLook look, std::uint16_t group) {
    render::Body b;
    b.id = id;
    b.deck = 1;
    b.at = Vec2(x, y);
    b.look = look;
    b.group = group;
    return b;
  };
  s.bodies = {body(0, 5, 0, render::BodyLook::Moving, 0), body(1, 8, 2, render::BodyLook::Moving, 1),
              body(2, 10, -2, render::BodyLook::Interrupted, 0), body(3, 17, 3, render::BodyLook::Arrived, 1),
              body(4, 3, -3, render::BodyLook::Avatar, 0)};
  s.bodies[4].heading = 0.3;
  s.bodies[4].speed = 1.0;
  s.labels = {{4, "ana"}};
  s.doors_open = {false};
  s.hud = {"render-test / still", 0.0, 0.0, 0.0, 1, 4, 1, ""};
  return s;
}

}  // namespace velos::test
