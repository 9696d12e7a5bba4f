#pragma once
/// What one picture shows: the state of a run or session at one sim time, as the renderer draws
/// it. Built by a timeline (render/timeline/) from a run, a recording or a live session.
#include <cstdint>
#include <string>
#include <vector>

#include "common/math/Vec.hpp"

namespace velos::render {

/// How a body looks, in order of precedence when several hold (see docs/capture.md).
enum class BodyLook : std::uint8_t {
  Moving,       ///< the colour of its population or group
  Waiting,      ///< grey: waiting for its response time
  Interrupted,  ///< red and crouched: stopped by a motion-induced interruption
  Arrived,      ///< pale: at its target
  Avatar,       ///< gold, with its participant's name above it
};

struct Body {
  std::uint32_t id{0};
  std::uint16_t deck{0};
  Vec2 at{Vec2::Zero()};       ///< m, ship frame
  double heading{0.0};         ///< rad from +x towards +y: where it faces (its velocity)
  double speed{0.0};           ///< m/s
  BodyLook look{BodyLook::Moving};
  std::uint16_t group{0};      ///< index of its population or group (its colour)
};

struct BlockedArea {
  std::uint16_t deck{0};
  Vec2 min{Vec2::Zero()}, max{Vec2::Zero()};  ///< m, ship frame
};

struct Label {
  std::uint32_t agent{0};  ///< the body it names
  std::string text;
};

/// The figures of the head-up display.
struct HudFigures {
  std::string case_name;
  double hs{0.0}, tp{0.0};    ///< m, s (0: still water)
  double heading{0.0};        ///< rad, wave heading relative to the ship
  std::size_t arrived{0}, total{0};
  std::size_t miis{0};        ///< motion-induced interruptions so far
  std::string motion;         ///< what moves the ship when no sea state does (hs 0): "motion history", ...; empty: still water
};

struct ViewState {
  double t{0.0};                        ///< s, sim time
  Vec3 ship_translation{Vec3::Zero()};  ///< surge, sway, heave of P, m
  Vec3 ship_rotation{Vec3::Zero()};     ///< roll, pitch, yaw, rad
  std::vector<Body> bodies;
  std::vector<bool> doors_open;         ///< by the scene's door index
  std::vector<BlockedArea> blocked;
  std::vector<Label> labels;
  HudFigures hud;
};

}  // namespace velos::render
