#pragma once
/// The colours of every picture and video (one legend, docs/capture.md). Linear RGB, 0..1, before
/// lighting.
#include <array>
#include <cstdint>

#include "render/scene/ViewState.hpp"

namespace velos::render::palette {

using Colour = std::array<float, 3>;

inline constexpr Colour kSky{0.78f, 0.86f, 0.94f};       // the clear colour: what no geometry covers
inline constexpr Colour kSea{0.10f, 0.30f, 0.50f};
inline constexpr Colour kHull{0.32f, 0.34f, 0.38f};
inline constexpr Colour kFloor{0.86f, 0.84f, 0.78f};
inline constexpr Colour kWall{0.60f, 0.62f, 0.66f};
inline constexpr Colour kStair{0.70f, 0.58f, 0.40f};
inline constexpr Colour kDoorClosed{0.55f, 0.12f, 0.10f};  // a solid leaf across the doorway
inline constexpr Colour kDoorOpen{0.20f, 0.70f, 0.30f};    // a flat green sill
inline constexpr Colour kBlocked{0.85f, 0.30f, 0.05f};     // a low orange barrier over the area
inline constexpr Colour kAssembly{0.93f, 0.86f, 0.55f};    // the floor of an assembly station
inline constexpr Colour kExit{0.60f, 0.78f, 0.95f};        // the floor of an exit area
inline constexpr Colour kWaiting{0.55f, 0.55f, 0.55f};
inline constexpr Colour kInterrupted{0.95f, 0.05f, 0.05f};
inline constexpr Colour kArrived{0.80f, 0.92f, 0.80f};
inline constexpr Colour kAvatar{1.00f, 0.80f, 0.05f};

/// Population and group colours, by index modulo their count: none is red, grey, pale or gold.
inline constexpr std::array<Colour, 6> kGroups{{
    {0.15f, 0.35f, 0.90f},  // blue
    {0.00f, 0.60f, 0.60f},  // teal
    {0.55f, 0.25f, 0.75f},  // purple
    {0.10f, 0.55f, 0.15f},  // green
    {0.90f, 0.45f, 0.70f},  // pink
    {0.40f, 0.25f, 0.10f},  // brown
}};

inline Colour body(BodyLook look, std::uint16_t group) {
  switch (look) {
    case BodyLook::Waiting: return kWaiting;
    case BodyLook::Interrupted: return kInterrupted;
    case BodyLook::Arrived: return kArrived;
    case BodyLook::Avatar: return kAvatar;
    case BodyLook::Moving: break;
  }
  return kGroups[group % kGroups.size()];
}

}  // namespace velos::render::palette
