#pragma once
// Lift and drag coefficients of the wing as functions of the angle of attack, with stall.

#include <array>

#include "flock2/flight/flight_params.hpp"

namespace flock2 {

/// The wing profile: C_L(alpha) and C_D(alpha), alpha the angle of attack [rad] between the body
/// forward axis and the airflow in the body's symmetry plane (positive nose up).
///
/// Attached flow is the lifting line of a cambered wing, C_L = C_L0 + a*alpha with the slope
/// a = 2*pi / (1 + 2/AR) (Prandtl, elliptic loading) and AR = b^2/A. Past the stall angle
/// alpha_0 the flow separates and C_L blends into the flat-plate value 2 sign(alpha) sin^2(alpha)
/// cos(alpha) with the sigmoid sigma(alpha) of Beard & McLain (2012) eqs. 4.9-4.10:
///   C_L = (1 - sigma) (C_L0 + a alpha) + sigma 2 sign(alpha) sin^2(alpha) cos(alpha)
///   C_D = C_D,trim + sigma(alpha) 2 sin^2(alpha)        (separation drag)
/// C_L0 is calibrated so that C_L(0) = C_L,trim exactly: alpha = 0 is the level-flight trim at
/// the paper's 10 m/s, where lift (along the body up axis) is perpendicular to the airflow.
class WingProfile {
 public:
  /// Builds the profile from `params` (lift_coefficient_trim, drag_coefficient_trim, wing_span,
  /// wing_area, stall_angle, stall_sharpness). Throws std::invalid_argument on impossible values.
  explicit WingProfile(const FlightParams& params);

  double liftCoefficient(double alpha) const;  ///< C_L(alpha), alpha [rad]
  double dragCoefficient(double alpha) const;  ///< C_D(alpha), alpha [rad]

  /// The attached-flow angle of attack that gives `lift_coefficient`, clamped to the monotonic
  /// branch [minLiftAngle(), maxLiftAngle()] [rad]. Interpolates a table of the branch built
  /// once (1024 intervals), so the step does no iteration.
  double angleForLift(double lift_coefficient) const;

  double liftSlope() const { return slope_; }             ///< a [1/rad]
  double zeroAngleLift() const { return lift_at_zero_; }  ///< C_L0 of the attached line
  double maxLiftAngle() const { return max_angle_; }      ///< angle of C_L,max [rad]
  double maxLift() const { return max_lift_; }            ///< C_L,max
  double minLiftAngle() const { return min_angle_; }      ///< angle of C_L,min [rad]
  double minLift() const { return min_lift_; }            ///< C_L,min (negative stall)

 private:
  double stallBlend(double alpha) const;  // sigma(alpha) in [0, 1]

  double slope_;
  double lift_at_zero_;
  double drag_trim_;
  double stall_angle_;
  double sharpness_;
  double max_angle_, max_lift_, min_angle_, min_lift_;
  static constexpr int kTableIntervals = 1024;
  std::array<double, kTableIntervals + 1> lift_table_;  // C_L at evenly spaced angles
};

}  // namespace flock2
