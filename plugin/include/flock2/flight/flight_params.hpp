#pragma once
// The flight parameters of one bird species: the user-facing description, SI units.
// Defaults are the paper's Appendix A (Hoetzlein 2024) for the starling, Sturnus vulgaris; the
// values the paper does not give are this project's, marked "ours" with their reasoning.

namespace flock2 {

/// Principal moments of inertia of the bird body about its centre of mass [kg m^2].
struct BodyInertia {
  /// About the forward axis F (roll). Ours: wings as two 5 g rods from 0.02 m to 0.19 m off the
  /// axis (1.34e-4) plus a 70 g ellipsoidal body of 0.2 x 0.05 x 0.05 m (1.75e-5).
  double roll = 1.5e-4;
  /// About the up axis U (yaw): the wings' 1.34e-4 plus the body's 1.49e-4. Ours, as above.
  double yaw = 2.8e-4;
  /// About the side axis S (pitch): the body's 1.49e-4 plus the wing chord, small. Ours.
  double pitch = 1.5e-4;
};

/// How the attitude servo's PD law meets Bullet's substep (flight.attitude_servo).
enum class AttitudeServo {
  /// The gains act on the state at the start of the substep (a textbook PD law). Bullet's
  /// semi-implicit Euler step then limits omega_n dt, and near that limit the damping rings at
  /// the step's Nyquist frequency (docs/murmuration/readings.md, stop 27).
  kExplicit,
  /// The gains act on the state predicted at the end of the substep, after the stable PD law of
  /// Tan, Liu & Turk 2011 (IEEE CG&A 31(4)), the error predicted as Bullet steps the body (which
  /// adds k dt^2 to their 1 + c dt): alpha = (k (e + dt u) + c u) / (1 + c dt + k dt^2), e the
  /// orientation error, u the rate error. The same law as dt -> 0; the servo has no step limit
  /// of its own, and only the weathercock torque, stepped explicitly, limits dt (bandwidth 14
  /// at dt 5 ms, against the explicit law's 9.13). Ours.
  kImplicit,
};

/// Flight parameters: aerodynamics, thrust, speed band and the attitude controller.
/// Build a FlightModel from it once; the step reads only the FlightModel.
struct FlightParams {
  // --- Body and air (paper Appendix A) ---
  double mass = 0.08;          ///< m [kg], Appendix A
  double wing_area = 0.0224;   ///< A [m^2], Appendix A
  double wing_span = 0.38;     ///< b [m], starling span 0.37-0.42 m (ours: mid value); sets AR
  double air_density = 1.225;  ///< rho [kg/m^3], Appendix A
  double gravity = 9.8;        ///< g [m/s^2], Appendix A; acts along world -y
  BodyInertia inertia{};       ///< [kg m^2], ours (see BodyInertia)

  // --- Wing profile (section 2.7 eqs. 20-22; calibration section 3.1) ---
  /// C_L at the trim angle of attack (alpha = 0: body forward along the airflow), Appendix A and
  /// section 3.1: 0.5714 carries 0.08 kg in level flight at 10 m/s.
  double lift_coefficient_trim = 0.5714;
  /// C_D at the trim angle, Appendix A (C_L / (L/D) with L/D = 3.3).
  double drag_coefficient_trim = 0.1731;
  /// Stall angle of attack alpha_0 [rad]. Ours: 15 degrees; the paper gives none and notes
  /// that flapping birds avoid stall better than fixed wings (section 2.7). With the lifting-line
  /// slope this puts C_L,max near 1.5, within the 1.2-1.8 reported for small passerines.
  double stall_angle = 0.2617993877991494;
  /// Sharpness M of the stall transition [1/rad], Beard & McLain, Small Unmanned Aircraft
  /// (2012) eq. 4.10 (their value 50).
  double stall_sharpness = 50.0;
  /// Fraction of the maximum lift coefficient the controller commands (ours: 0.9 keeps a margin
  /// from stall, as a pilot does).
  double usable_lift_fraction = 0.9;

  // --- Thrust and speed band (section 2.7 eq. 23, section 3.1 eq. 25) ---
  double thrust = 0.2373;   ///< k_power [N], Appendix A; along the direction of motion
  double min_speed = 5.0;   ///< v_min [m/s], Appendix A; thrust raised below it
  double max_speed = 18.0;  ///< v_max [m/s], Appendix A; thrust cut above it
  /// Thrust change per m/s outside [v_min, v_max] [1/(m/s)]: the thrust factor is
  /// 1 + gain*(v_min - v) below and max(0, 1 - gain*(v - v_max)) above. Ours.
  double speed_band_gain = 1.0;
  /// Speed hold toward cruise_speed with this time constant [s]; 0 = off (the paper's thrust law:
  /// k_power inside the band). When on, the thrust gains m (v_cruise - v) / cruise_hold_time on
  /// top of the band's (floored at 0 in all), the speed control of Hildenbrandt et al. 2010
  /// (tau about 1 s). Ours, on by default since stop 23: a bird that keeps turning loses kinetic
  /// energy the band's constant thrust does not give back (docs/murmuration/readings.md, stop 22).
  double cruise_hold_time = 1.0;
  double cruise_speed = 10.0;  ///< v_cruise [m/s]: the paper's v_init and trim speed (section 3.1)

  // --- Attitude control (section 2.7 eqs. 17-19, Appendix A) ---
  /// k_r [s]: time to achieve a demanded turn. Appendix A gives 250 ms; the default is 70 ms, the
  /// turn time constant of the author's program that flew the paper's flocks (κ (180/π) = 0.0716
  /// of the error per 5 ms step; docs/murmuration/readings.md, stop 21).
  double reaction_time = 0.07;
  /// k_s, Appendix A (70 %). Here the stiffness of the aerodynamic restoring (weathercock)
  /// torque toward the direction of motion, as a fraction of the attitude servo's stiffness at
  /// trim dynamic pressure; it scales with dynamic pressure.
  double dynamic_stability = 0.7;
  /// Attitude servo natural frequency times k_r (ours: omega_n = 100 rad/s at k_r = 70 ms). 7
  /// since stop 33, fitted with the implicit servo to the murmuration's acceptance targets
  /// (seeds 1-3: flock, polarization, shape) and the demo's (ten seeds); 5 before
  /// (docs/murmuration/readings.md, stops 32-33).
  double attitude_bandwidth = 7.0;
  double attitude_damping = 1.0;  ///< damping ratio zeta of the attitude servo (ours: critical)
  /// Whether the servo's gains act on the substep's start or its predicted end (ours). Implicit
  /// since stop 33: the explicit law rings at the step near its limit, which at bandwidth 7 made
  /// the angular acceleration's low band 190x larger (readings.md, stop 33).
  AttitudeServo attitude_servo = AttitudeServo::kImplicit;
  /// Gain of the path-levelling pitch demand, -level_gain * gamma added to the pitch demand
  /// (gamma = flight-path angle). Ours; it plays the role of the author's pitch_decay
  /// (docs/design.md, "The author's program"): with no pitch demand a bird flies level.
  double level_gain = 1.0;
};

/// The paper's Appendix A flight values taken literally: the defaults but for k_r 250 ms and
/// no speed hold (the two defaults that differ from it; README, "Constants that differ"), flown
/// by the servo of the project's first 32 stops (explicit, bandwidth 5: Appendix A has no servo),
/// so that what was measured with this flight law stands (the falcon flies it too).
inline FlightParams appendixAFlightParams() {
  FlightParams p;
  p.reaction_time = 0.25;    // s, Appendix A
  p.cruise_hold_time = 0.0;  // the paper's thrust law: k_power inside the band
  p.attitude_bandwidth = 5.0;
  p.attitude_servo = AttitudeServo::kExplicit;
  return p;
}

}  // namespace flock2
