#include "flock2/analysis/field_reference.hpp"

#include <limits>

namespace flock2 {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kAB = "Ballerini et al. 2008, Anim. Behav. 76, Table 1";
constexpr const char* kC = "Cavagna et al. 2010, PNAS 107";

// Angles from the published |cosines| c +- sd: acos(c) with the range acos(c +- 2 sd).
const FieldReference kReferences[] = {
    {"nearest-neighbour distance r1, border-corrected [m]", "r1_m", 0.68, 1.51, false,
     "0.68-1.51 m over 10 flocks", kAB, "range over flocks; secondary"},
    {"number density [birds/m^3]", "density_per_m3", 0.04, 0.8, false, "0.04-0.8 per m^3", kAB,
     "range over flocks; secondary"},
    {"border / interior density", "border_interior_density_ratio", 1.0, kInf, false,
     "the border is denser than the interior", "Ballerini et al. 2008, Anim. Behav. 76, abstract",
     "above 1; abstract (the ratio itself not checked)"},
    {"aspect ratio I2/I1", "I2_over_I1", 2.0, 3.6, false, "2.8 +- 0.4", kAB,
     "mean +- 2 s.d.; secondary"},
    {"aspect ratio I3/I1", "I3_over_I1", 3.6, 7.6, false, "5.6 +- 1.0", kAB,
     "mean +- 2 s.d.; secondary"},
    {"thin axis I1 to gravity [deg]", "thin_axis_gravity_deg", 0.0, 31.8, false,
     "|I1.G| = 0.93 +- 0.04 (22 deg)", kAB, "acos(mean +- 2 s.d.); secondary"},
    {"mean velocity to the vertical [deg]", "velocity_gravity_deg", 76.7, 88.3, true,
     "|V.G| = 0.13 +- 0.05 (83 deg)", kAB, "acos(mean +- 2 s.d.); secondary"},
    {"mean velocity to the thin axis I1 [deg]", "velocity_thin_axis_deg", 69.5, 88.3, false,
     "|V.I1| = 0.19 +- 0.08 (79 deg)", kAB, "acos(mean +- 2 s.d.); secondary"},
    {"polarization", "polarization", 0.844, 0.995, false,
     "0.96 +- 0.03, 0.844-0.995 over 24 flocks", kC,
     "range over flocks; secondary (project target: ~0.96)"},
    {"mean speed [m/s]", "mean_speed_mps", 6.8, 19.1, false, "6.8-19.1 m/s over 24 flocks",
     "Cavagna et al. 2010, PNAS 107, SI", "range over flocks; secondary"},
    {"flock size L [m]", "flock_size_L_m", 9.1, 85.7, false, "9.1-85.7 m, 122-4,268 birds", kC,
     "range over flocks; secondary"},
    {"xi / L, velocity", "xi_velocity_over_L", 0.245, 0.455, false, "xi = 0.35 L (r = 0.98)",
     "Cavagna et al. 2010, PNAS 107, Fig. 2", "the slope +- 30 % (ours); secondary"},
    {"xi / L, speed", "xi_speed_over_L", 0.252, 0.468, false, "xi_sp = 0.36 L (r = 0.97)",
     "Cavagna et al. 2010, PNAS 107, Fig. 4", "the slope +- 30 % (ours); secondary"},
    {"slope of xi against L, velocity", "xi_velocity_slope", 0.245, 0.455, false,
     "0.35 (r = 0.98), 24 flocks", "Cavagna et al. 2010, PNAS 107, Fig. 2",
     "+- 30 % (ours); secondary (project target: scale-free)"},
    {"turn propagation speed [m/s]", "propagation_speed_mps", 20.0, 40.0, false,
     "20-40 m/s, linear and undamped", "Attanasi et al. 2014, Nat. Phys. 10, Fig. 2",
     "the project target and press reports; the preprint's table (9.4-21.3 m/s) not checked"},
    {"orientation wave speed (kymograph) [m/s]", "kymograph_speed_mps", 20.0, 40.0, false,
     "as the turn propagation speed", "Attanasi et al. 2014, Nat. Phys. 10",
     "the same range as above (ours)"},
};

}  // namespace

std::span<const FieldReference> fieldReferences() {
  return kReferences;
}

}  // namespace flock2
