#pragma once
/// Walking speed in smoke: the fraction of a walker's clear-air speed left at an extinction
/// coefficient K, and K from a visibility (docs/hazards.md, with the sources and their limits).
#include <algorithm>

namespace velos::hazard {

/// Frantzich & Nilsson (2003, Lund report 3126), as FDS+Evac applies it (evac.f90,
/// SMOKE_SPEED_ALPHA and SMOKE_SPEED_BETA): v = v0 (1 + (beta / alpha) K), alpha = 0.706 m/s,
/// beta = -0.057 m^2/s, never below 0.1 v0 (FDS+Evac's default floor; read second-hand).
struct SmokeSpeedLaw {
  double alpha{0.706};     ///< m/s
  double beta{-0.057};     ///< m^2/s
  double min_factor{0.1};  ///< dimensionless
  /// The speed factor at extinction coefficient `k` (1/m; k <= 0 is clear air).
  [[nodiscard]] double factor(double k) const { return k <= 0.0 ? 1.0 : std::max(min_factor, 1.0 + beta / alpha * k); }
};

/// Visibility S = C / K (Jin): C = 3 for light-reflecting signs, FDS's default; 8 for lit ones.
inline constexpr double kVisibilityConstant = 3.0;

/// The extinction coefficient (1/m) that a visibility of `visibility_m` (m, > 0) stands for.
[[nodiscard]] inline double extinction_from_visibility(double visibility_m, double c = kVisibilityConstant) {
  return c / visibility_m;
}

}  // namespace velos::hazard
