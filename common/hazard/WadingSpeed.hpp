#pragma once
/// Walking speed in standing water: the fraction of a walker's dry speed left at a water depth
/// (docs/hazards.md, with the source and what could not be verified).
#include <algorithm>

namespace velos::hazard {

/// Li, Song, Zhang & Bode (2026, Acta Polytechnica CTU Proceedings 57; 188 participants at 0,
/// 0.35, 0.60 and 0.90 m, read in the abstract only): from dry to 0.35 m the walking speed fell
/// 38.6% (men) and 44.8% (women), and deeper water changed it progressively less. Here: linear from
/// 1 at 0 m to 1 - 0.417 (their mean) at 0.35 m, then flat to 0.9 m, the deepest walked in both
/// studies read. Deeper water is not modelled: a zone there must be impassable. Unverified: the
/// shape between the depths (no table of speeds was read) and the flat part past 0.35 m.
struct WadingSpeedLaw {
  double reference_depth{0.35};      ///< m
  double factor_at_reference{0.583};  ///< dimensionless
  double deepest{0.9};               ///< m: beyond, no data
  [[nodiscard]] double factor(double depth) const {
    if (depth <= 0.0) return 1.0;
    const double d = std::min(depth, reference_depth);
    return 1.0 - (1.0 - factor_at_reference) * d / reference_depth;
  }
};

}  // namespace velos::hazard
