#pragma once
/// A motion source under a slowly varying mean heel and trim (a flooding's list, docs/hazards.md):
/// the angles are added to the source's roll and pitch, their rates to its angular velocity. Heel
/// is positive to starboard (starboard side down: positive roll about x forward), trim positive
/// by the bow (bow down: positive pitch about y to port). Between the given times the angles are
/// linear; their angular acceleration (zero within each segment, an impulse at its ends) is left
/// out: a flooding's list changes over minutes, the waves' over seconds.
#include <memory>

#include "common/math/PiecewiseLinear.hpp"
#include "common/ship/MotionSource.hpp"

namespace velos::ship {

class MeanInclination final : public MotionSource {
 public:
  /// `heel` and `trim`: rad against s from the start of the run.
  MeanInclination(std::shared_ptr<const MotionSource> source, PiecewiseLinear heel, PiecewiseLinear trim)
      : source_(std::move(source)), heel_(std::move(heel)), trim_(std::move(trim)) {}

  [[nodiscard]] ShipState at(double t) const override {
    ShipState s = source_->at(t);
    s.rotation.x() += heel_(t);
    s.rotation.y() += trim_(t);
    constexpr double h = 1e-3;  // s: the rate of a piecewise-linear angle, centred (exact within a segment)
    s.angular_velocity.x() += (heel_(t + h) - heel_(t - h)) / (2.0 * h);
    s.angular_velocity.y() += (trim_(t + h) - trim_(t - h)) / (2.0 * h);
    return s;
  }

 private:
  std::shared_ptr<const MotionSource> source_;
  PiecewiseLinear heel_, trim_;
};

}  // namespace velos::ship
