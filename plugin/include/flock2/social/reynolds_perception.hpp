#pragma once
// The Reynolds baseline (paper section 3; docs/design.md, "The Reynolds baseline"): social
// terms as 3-D forces.

#include <span>

#include "flock2/neighbours/periodic_box.hpp"
#include "flock2/social/flock2_perception.hpp"
#include "flock2/social/perception_interfaces.hpp"
#include "flock2/social/social_params.hpp"

namespace flock2 {

/// Strengths of the Reynolds forces, Appendix A ("Reynolds' parameters").
struct ReynoldsParams {
  double avoid = 0.16;      ///< R_avoid [N]: away from the neighbours, per mean unit direction
  double align = 0.60;      ///< R_align [N s/m]: toward the neighbours' mean velocity
  double cohesion = 0.08;   ///< R_cohes [N/m]: toward the neighbours' centroid
  double min_speed = 10.0;  ///< speed floor [m/s], section 3.1 ("artificially set ... 10 m/s")
  /// Vertical push in the ground and ceiling bands at the boundary [m/s^2], falling linearly to
  /// 0 across the band (ours: the paper's Reynolds wraps or ignores height; birds here share a
  /// world with a ground).
  double altitude_accel = 5.0;
};

/// F_i = -R_avoid mean_j(u_ij) + R_align (mean_j v_j - v_i) + R_cohes (mean_j p_j - p_i)
///       + m a_alt (band terms),
/// over the k nearest visible neighbours j (u_ij the unit vector from i to j, nearest periodic
/// image), zero social part without neighbours. This is the author's GPU formulation that the
/// paper's energy table compares against (docs/design.md, "The author's program") with
/// Appendix A strengths. No boundary term (the paper's Reynolds has none).
class ReynoldsPerception final : public SocialForceSource {
 public:
  ReynoldsPerception(const ReynoldsParams& params, double mass, const PeriodicBox& box,
                     const AltitudeLimits& limits, double ground_band, double ceiling_band);
  void computeForces(const SubstepView& view, std::span<Vec3> forces) override;
  const ReynoldsParams& params() const { return params_; }

 private:
  ReynoldsParams params_;
  double mass_;
  PeriodicBox box_;
  AltitudeLimits limits_;
  double ground_band_, ceiling_band_;
};

}  // namespace flock2
