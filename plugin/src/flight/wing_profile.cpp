#include "flock2/flight/wing_profile.hpp"

#include "flock2/flight/body_state.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace flock2 {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("flight parameters: ") + what);
}

double flatPlateLift(double alpha) {
  const double s = std::sin(alpha);
  return 2.0 * (alpha < 0 ? -1.0 : 1.0) * s * s * std::cos(alpha);
}

}  // namespace

WingProfile::WingProfile(const FlightParams& p)
    : drag_trim_(p.drag_coefficient_trim),
      stall_angle_(p.stall_angle),
      sharpness_(p.stall_sharpness) {
  require(p.wing_area > 0, "wing_area must be > 0 m^2");
  require(p.wing_span > 0, "wing_span must be > 0 m");
  require(p.lift_coefficient_trim > 0, "lift_coefficient_trim must be > 0");
  require(p.drag_coefficient_trim > 0, "drag_coefficient_trim must be > 0");
  require(p.stall_angle > 0 && p.stall_angle < kPi / 4, "stall_angle must be in (0, 45) degrees");
  require(p.stall_sharpness > 0, "stall_sharpness must be > 0 per rad");
  const double aspect = p.wing_span * p.wing_span / p.wing_area;
  slope_ = 2.0 * kPi / (1.0 + 2.0 / aspect);
  // Calibrate C_L0 so that the blended curve passes exactly through C_L,trim at alpha = 0.
  lift_at_zero_ = p.lift_coefficient_trim / (1.0 - stallBlend(0.0));
  // The attached branch: walk from alpha = 0 in 0.01 degree steps until C_L stops rising
  // (positive stall) and stops falling (negative stall), within +-45 degrees.
  const double step = 0.01 * kPi / 180.0;
  const double limit = kPi / 4;
  max_angle_ = 0.0;
  while (max_angle_ < limit && liftCoefficient(max_angle_ + step) > liftCoefficient(max_angle_)) {
    max_angle_ += step;
  }
  min_angle_ = 0.0;
  while (min_angle_ > -limit && liftCoefficient(min_angle_ - step) < liftCoefficient(min_angle_)) {
    min_angle_ -= step;
  }
  max_lift_ = liftCoefficient(max_angle_);
  min_lift_ = liftCoefficient(min_angle_);
  require(min_angle_ < 0 && max_angle_ > 0 && min_lift_ < p.lift_coefficient_trim &&
              max_lift_ > p.lift_coefficient_trim,
          "the wing profile has no attached-flow range around the trim angle");
  for (int i = 0; i <= kTableIntervals; ++i) {
    lift_table_[i] = liftCoefficient(min_angle_ + (max_angle_ - min_angle_) * i / kTableIntervals);
  }
}

double WingProfile::stallBlend(double alpha) const {
  const double x_lo = -sharpness_ * (alpha - stall_angle_);
  const double x_hi = sharpness_ * (alpha + stall_angle_);
  if (x_lo < 700.0 && x_hi < 700.0) {  // exp() stays finite (it overflows above ~709)
    const double lo = std::exp(x_lo), hi = std::exp(x_hi);
    return (1.0 + lo + hi) / ((1.0 + lo) * (1.0 + hi));
  }
  // The same blend as 1 - (1 - s_lo)(1 - s_hi) with s = 1 / (1 + e^x), each logistic taken
  // from e^-x when x is large, so a sharp stall (large stall_sharpness) cannot overflow.
  auto logistic = [](double x) {  // 1 / (1 + e^x)
    return x > 0 ? std::exp(-x) / (1.0 + std::exp(-x)) : 1.0 / (1.0 + std::exp(x));
  };
  const double s_lo = logistic(x_lo), s_hi = logistic(x_hi);
  return s_lo + s_hi - s_lo * s_hi;
}

double WingProfile::liftCoefficient(double alpha) const {
  const double sigma = stallBlend(alpha);
  return (1.0 - sigma) * (lift_at_zero_ + slope_ * alpha) + sigma * flatPlateLift(alpha);
}

double WingProfile::dragCoefficient(double alpha) const {
  const double s = std::sin(alpha);
  return drag_trim_ + (stallBlend(alpha) - stallBlend(0.0)) * 2.0 * s * s;
}

double WingProfile::angleForLift(double cl) const {
  if (cl >= max_lift_) return max_angle_;
  if (cl <= min_lift_) return min_angle_;
  // C_L is monotonic on [min_angle_, max_angle_]: find the table interval, interpolate.
  const auto it = std::upper_bound(lift_table_.begin(), lift_table_.end(), cl);
  const int i = std::clamp(static_cast<int>(it - lift_table_.begin()) - 1, 0, kTableIntervals - 1);
  const double f = (cl - lift_table_[i]) / (lift_table_[i + 1] - lift_table_[i]);
  return min_angle_ + (max_angle_ - min_angle_) * (i + f) / kTableIntervals;
}

}  // namespace flock2
