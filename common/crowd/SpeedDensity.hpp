#pragma once
/// People walk slower where it is crowded: the fraction of its free speed a person can walk at
/// against the density around it (persons per m^2), and how that density is measured.
#include "common/math/PiecewiseLinear.hpp"

namespace velos::crowd {

struct SpeedDensity {
  bool enabled{false};
  /// Density (p/m^2) -> fraction of the free speed. The default is the IMO corridor table
  /// (MSC.1/Circ.1533 annex 2: 1.2 m/s up to 0.5 p/m^2, 0.67 at 1.9, 0.20 at 3.2, 0.10 from 3.5)
  /// divided by its free speed 1.2 m/s, so that a crowd's flow peaks at the table's 1.3 p/(m s).
  PiecewiseLinear factor{std::vector<std::pair<double, double>>{
      {0.5, 1.0}, {1.9, 0.67 / 1.2}, {3.2, 0.20 / 1.2}, {3.5, 0.10 / 1.2}}};
  /// m: the density is of the others within this distance ahead (a half disc in the direction
  /// the person walks; the whole disc when it stands).
  double radius{1.0};
};

}  // namespace velos::crowd
