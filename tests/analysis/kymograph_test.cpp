#include "flock2/analysis/kymograph.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/planted_turn.hpp"

namespace flock2 {
namespace {

TEST(Kymograph, APlantedTurnMovesAlongTheLongAxisAtItsSpeed) {
  // The turn enters a 60 m long flock at its -x end and travels at 20 m/s; bins of 3 m.
  const std::vector<Vec3> lattice = test::cubicLattice(61, 4, 7, 1.0, Vec3(0, 50, 0));
  const FlockTracks tracks =
      test::plantedTurn(lattice, Vec3(0, 51.5, 3), 20.0, 1.0, 0.5, 6.0, 0.05);
  const Kymograph k = measureKymograph(tracks);
  ASSERT_EQ(k.position.size(), 20u);
  EXPECT_EQ(k.signal, "angular_acceleration_radps2");
  EXPECT_NEAR(std::abs(k.axis.x()), 1.0, 1e-9);
  EXPECT_NEAR(k.bin_width, 3.0, 1e-9);
  std::printf(
      "[measured] planted 20 m/s: kymograph lag %.4f s, wave speed %.2f m/s, "
      "alignment %.3f\n",
      k.lag, std::abs(k.wave_speed), k.alignment);
  EXPECT_NEAR(std::abs(k.wave_speed), 20.0, 2.0);
  // The wave runs from the source's end: toward +x, whichever way the axis points.
  EXPECT_GT(k.wave_speed * k.axis.x(), 0.0);
  // Birds yaw, they do not bank.
  for (double b : k.bank) EXPECT_NEAR(b, 0.0, 1e-9);
}

// A flock 60 m deep along its flight (+x, x from 0 to 60 m) and 120 m wide (z, its long axis);
// a banked plane turn enters at the back at 1 s (the source 100 km behind) and travels forward
// at 20 m/s, leaving the front at 4.5 s. Bins of 3 m are 0.15 s apart: 7.5 samples of 0.02 s.
constexpr double kAlongTheFlightSpeed = 20.0;  // [m/s]
FlockTracks turnAlongTheFlight() {
  const std::vector<Vec3> lattice = test::cubicLattice(61, 3, 121, 1.0, Vec3(0, 50, 0));
  const double source_x = -1.0e5;
  return test::plantedTurn(lattice, Vec3(source_x, 51, 60), kAlongTheFlightSpeed,
                           1.0 + source_x / kAlongTheFlightSpeed, 0.5, 6.0, 0.02,
                           /*banked=*/true);
}

TEST(Kymograph, AlongTheFlightItSeesATurnCrossTheFlockThatTheLongAxisDoesNot) {
  // A whole-sample lag alone would give 21.4 or 18.75 m/s; the parabola's vertex is judged
  // within 1 m/s (a peak that is not a parabola leaves it a few per cent off).
  const double speed = kAlongTheFlightSpeed;
  const FlockTracks tracks = turnAlongTheFlight();
  KymographParams along_flight;
  along_flight.axis = KymographAxis::kVelocity;
  const Kymograph flight = measureKymograph(tracks, along_flight);
  EXPECT_NEAR(flight.axis.x(), 1.0, 1e-9);
  EXPECT_NEAR(flight.bin_width, 3.0, 1e-9);
  std::printf("[measured] planted 20 m/s along the flight: wave speed %.2f m/s, alignment %.3f\n",
              flight.wave_speed, flight.alignment);
  EXPECT_NEAR(flight.wave_speed, speed, 1.0);  // positive: forward, with the flight
  // The bank angle carries the same wave.
  std::printf("[measured] its bank: wave speed %.2f m/s, alignment %.3f\n", flight.bank_wave_speed,
              flight.bank_alignment);
  EXPECT_NEAR(flight.bank_wave_speed, speed, 1.0);
  // Bins n apart lag n times as much, every pair a copy: the fit over all ten separations.
  ASSERT_EQ(flight.bank_reach_lag.size(), 10u);
  for (std::size_t n = 1; n <= 10; ++n) {
    EXPECT_NEAR(flight.bank_reach_lag[n - 1], double(n) * 3.0 / speed, 0.01) << n << " bins";
    EXPECT_GT(flight.bank_reach_alignment[n - 1], 0.9) << n << " bins";
  }
  std::printf("[measured] its bank over 1-10 bins: %.2f m/s\n", flight.bank_reach_speed);
  EXPECT_NEAR(flight.bank_reach_speed, speed, 0.3);
  EXPECT_NEAR(flight.bank_reach_distance, 30.0, 1e-9);

  const Kymograph across = measureKymograph(tracks);
  EXPECT_NEAR(std::abs(across.axis.z()), 1.0, 1e-9);
  // Every bin along z turns within 0.004 s of the others (the source's curvature): no travel.
  EXPECT_LE(std::abs(across.lag), 0.002);
  EXPECT_GT(std::abs(across.wave_speed), 2000.0);
}

TEST(Kymograph, TheReachStopsAtTheFirstSeparationWhoseLagIsAtTheSearchLimit) {
  // The turn along the flight, searched only 0.5 s either way: bins 1-3
  // apart lag 0.15-0.45 s. At 4-6 bins (0.6-0.9 s) the best lag is the limit itself and the
  // peak may lie beyond it, so those separations are NaN, though their pairs were found; from 7
  // bins on the pulses no longer overlap within the search and the flat product's best lag is
  // unaligned. The fit stops at 9 m.
  const double speed = kAlongTheFlightSpeed;
  const FlockTracks tracks = turnAlongTheFlight();
  KymographParams params;
  params.axis = KymographAxis::kVelocity;
  params.max_lag = 0.5;
  const Kymograph k = measureKymograph(tracks, params);
  ASSERT_EQ(k.bank_reach_lag.size(), 10u);
  for (std::size_t n = 1; n <= 3; ++n)
    EXPECT_NEAR(k.bank_reach_lag[n - 1], double(n) * 3.0 / speed, 0.01) << n << " bins";
  // Four bins apart the pairs are still aligned: only the limit keeps it out of the fit.
  EXPECT_GE(k.bank_reach_alignment[3], params.reach_alignment);
  for (std::size_t n = 4; n <= 6; ++n) {
    EXPECT_TRUE(std::isnan(k.bank_reach_lag[n - 1])) << n << " bins";
    EXPECT_FALSE(std::isnan(k.bank_reach_alignment[n - 1])) << n << " bins: pairs were found";
  }
  for (std::size_t n = 7; n <= 10; ++n)
    EXPECT_LT(k.bank_reach_alignment[n - 1], params.reach_alignment) << n << " bins";
  std::printf("[measured] searched 0.5 s: reach %.1f m at %.2f m/s\n", k.bank_reach_distance,
              k.bank_reach_speed);
  EXPECT_NEAR(k.bank_reach_distance, 9.0, 1e-9);
  EXPECT_NEAR(k.bank_reach_speed, speed, 0.5);
}

TEST(Kymograph, ASimultaneousTurnHasNoTravel) {
  const std::vector<Vec3> lattice = test::cubicLattice(41, 3, 3, 1.0, Vec3(0, 50, 0));
  // An effectively infinite speed: every bird turns at once.
  const FlockTracks tracks = test::plantedTurn(lattice, Vec3(0, 51, 1), 1e9, 1.0, 0.5, 3.0, 0.05);
  const Kymograph k = measureKymograph(tracks);
  EXPECT_NEAR(k.lag, 0.0, 0.001);  // under a fiftieth of the 0.05 s sampling
  EXPECT_GT(std::abs(k.wave_speed), 1000.0);
  // A bank that never changes (the birds only yaw) leaves no usable bin: no bank bands.
  EXPECT_TRUE(std::isnan(k.bank_reach_speed));
  EXPECT_EQ(k.bank_reach_distance, 0.0);
  for (double a : k.bank_reach_alignment) EXPECT_TRUE(std::isnan(a));
}

}  // namespace
}  // namespace flock2
