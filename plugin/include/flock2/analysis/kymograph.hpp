#pragma once
// Orientation waves as a picture and a number: birds' turning binned along the flock's long
// axis (or its direction of flight) against time, and the speed at which activity moves from
// bin to bin.

#include <limits>
#include <string>
#include <vector>

#include "flock2/analysis/flock_tracks.hpp"

namespace flock2 {

/// The axis a kymograph bins the birds along.
enum class KymographAxis {
  kLong,      ///< the flock's long axis I3 at the first sample
  kVelocity,  ///< the flock's mean velocity at the first sample (+axis: the direction of
              ///< flight): a wave that crosses the flock against the flight (paper, Fig. 9)
              ///< has a negative speed
};

/// Settings of measureKymograph() (ours).
struct KymographParams {
  KymographAxis axis = KymographAxis::kLong;  ///< what the birds are binned along
  int bins = 20;                              ///< bins along the axis
  int min_birds = 3;  ///< a bin with fewer birds is left out of the wave speed
  /// Lags searched for the wave speed: -max_lag .. max_lag [s], at most half the tracks' span.
  double max_lag = 2.0;
  /// The bank bands' speed over separations is fitted over the bin pairs whose alignment at
  /// their best lag is at least this (ours).
  double reach_alignment = 0.5;
};

/// A kymograph of one flock. Birds are binned once, by their position along the axis at the
/// first sample (relative to its centroid): a bin follows the same birds, so what moves across
/// bins is information passed between birds, not birds moving.
struct Kymograph {
  /// The axis at the first sample (unit): the long axis I3, or the mean velocity's direction
  /// (the long axis if the birds' mean velocity is zero).
  Vec3 axis = Vec3::UnitX();
  double bin_width = 0;          ///< [m]
  std::vector<double> position;  ///< bin centres along the axis from the centroid [m]
  std::vector<int> birds;        ///< birds per bin
  std::vector<double> time;      ///< sample times [s]
  /// Mean activity of each bin at each sample, entry [t * bins + b]: |angular acceleration|
  /// [rad/s^2] from central differences of the bodies' angular velocity, or, for tracks without
  /// attitude, |radial acceleration| [m/s^2] (signal says which). 0 for an empty bin.
  std::vector<double> activity;
  std::string signal;  ///< "angular_acceleration_radps2" or "radial_acceleration_mps2"
  /// Mean bank angle of each bin [deg], positive right wing down (empty without attitude).
  std::vector<double> bank;
  /// The lag [s] that best aligns neighbouring bins: it maximises the mean over bin pairs
  /// (b, b+1) and samples t of z_b(t) z_{b+1}(t + lag), z the bin's activity in standard units:
  /// the best whole-sample lag, refined between samples by the vertex of the parabola through
  /// it and its two neighbours.
  double lag = 0;
  /// bin_width / lag [m/s]: positive when activity travels toward +axis; infinite for lag 0.
  double wave_speed = 0;
  /// That mean product at the best lag, the parabola's vertex value (about 1 for bins that are
  /// shifted copies; it can pass 1 slightly, the series being standardised over all samples).
  double alignment = 0;
  /// The same for the bins' mean bank angle (0 without attitude): the signal of a wave that
  /// shows as bands of birds banked alike (Hemelrijk et al. 2015), which the activity's
  /// flock-wide swings can hide.
  double bank_lag = 0;
  double bank_wave_speed = 0;  ///< bin_width / bank_lag [m/s]; infinite for lag 0
  double bank_alignment = 0;   ///< the mean product at bank_lag
  /// How far the bank bands travel: for bins n = 1 .. bins/2 apart (entry n - 1), the best lag
  /// [s] and the alignment at it of the bank angle, found as bank_lag is for n = 1; NaN where no
  /// pair of usable bins is n apart, and the lag NaN where it is the search's limit (max_lag, or
  /// half the tracks' span: the peak may lie beyond).
  std::vector<double> bank_reach_lag, bank_reach_alignment;
  /// separation = speed x lag fitted through the origin (least squares) over the separations
  /// from 1 bin on that are measured and aligned at least reach_alignment without a break [m/s]:
  /// the bands' speed across the flock, negative toward -axis; infinite if all their lags are
  /// 0; NaN if even the next bin is not that aligned (or without attitude).
  double bank_reach_speed = std::numeric_limits<double>::quiet_NaN();
  double bank_reach_distance = 0;  ///< the largest separation in that fit, 0 if none [m]
};

/// Kymograph of every bird of `tracks` (at least 3 samples).
Kymograph measureKymograph(const FlockTracks& tracks, const KymographParams& params = {});

}  // namespace flock2
