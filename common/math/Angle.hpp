#pragma once
/// Angles, rad.
#include <cmath>
#include <numbers>

namespace velos {

/// std::remainder(x, 2 pi): x brought into [-pi, pi], the same bits, without its cost for the
/// angles a small step leaves within (-3 pi, 3 pi): the remainder there is x - n 2 pi with n in
/// {-1, 0, 1} (ties to n = 0, as remainder's), and that difference is exact.
inline double wrap_angle(double x) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (!(std::abs(x) < 3.0 * std::numbers::pi)) return std::remainder(x, kTwoPi);
  if (x > std::numbers::pi) return x - kTwoPi;
  if (x < -std::numbers::pi) return x + kTwoPi;
  return x;
}

}  // namespace velos
