#pragma once
// The scene schema, written once: every table and key with its member, unit, range and meaning,
// in file order. Defaults are the members' own initialisers (scene.hpp and the parameter
// headers). A visitor walks it to read a scene (scene_loader.cpp), write the resolved scene
// (scene_writer.cpp) and list the keys for the reference (scene_schema.cpp).
//
// A key visitor has these calls (unit: "" for none; doc: meaning and source):
//   number(key, double&, Range, unit, doc)      angle(key, double& degrees, Range, doc)
//   integer(key, T&, lo, hi, unit, doc)         boolean(key, bool&, doc)
//   choice(key, Enum&, doc)                     text(key, std::string&, doc)
//   path(key, std::string&, doc)                vec3(key, Vec3&, unit, doc)
//   triple(key, double&, double&, double&, unit, doc)
//   appliesWhen(bool, only_for, current) -- the keys after it apply only when true
// A scene visitor has table(name, intro, fn(key visitor)) and
// array(name, intro, std::vector<T>&, fn(key visitor, T&)).

#include <cmath>
#include <limits>
#include <string>

#include "flock2/neighbours/neighbourhood.hpp"
#include "flock2/render/image.hpp"
#include "flock2/scene/scene.hpp"
#include "flock2/scene/scene_schema.hpp"

namespace flock2::schema {

/// A numeric range with open or closed ends.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};
inline Range atLeast(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, true};
}
inline Range above(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), true, true};
}
inline Range between(double lo, double hi) {
  return {lo, hi, false, false};
}

constexpr std::int64_t kMaxCount = 1'000'000'000;

template <class V>
void simulationKeys(V& v, SimulationSettings& s) {
  v.number("dt", s.dt, {0, 0.1, true, false}, "s",
           "substep (App. A); the world is stepped once per dt, one substep each");
  v.number("duration", s.duration, above(0), "s", "simulated time");
  v.number("settle_time", s.settle_time, atLeast(0), "s",
           "time before measurements count (App. A), < duration");
  v.integer("seed", s.seed, 0, std::numeric_limits<std::int64_t>::max(), "",
            "random seed of the spawns (`--seed` overrides)");
  v.choice("model", s.model, "the flocking model: the paper's, or the Reynolds baseline");
  v.choice("steering", s.steering,
           "Flock2 only: this project's torque-driven flight, or the kinematic comparison mode");
}

template <class V>
void worldKeys(V& v, WorldSettings& w) {
  v.vec3("min", w.min, "m", "lower bounds; paper section 3: a 200 m region");
  v.vec3("max", w.max, "m", "upper bounds; `max.y` is the ceiling");
  v.boolean("wrap", w.wrap,
            "horizontal wrap-around in x and z (paper section 3); needs at least 2 R + 1 m");
  v.number("air_density", w.air_density, above(0), "kg/m^3", "rho (App. A)");
  v.number("gravity", w.gravity, above(0), "m/s^2", "g (App. A), along -y");
  v.vec3("wind", w.wind, "m/s", "uniform wind; aerodynamics and thrust use the airflow v - wind");
  v.boolean("ground", w.ground, "a finite static box under the bounds (birds collide with it)");
  v.number("ground_height", w.ground_height, between(-1e6, 1e6), "m",
           "world y of the ground surface, in [min.y, max.y)");
}

// [flight] and [predator_flight]: one species' flight (flight/flight_params.hpp).
template <class V>
void flightKeys(V& v, FlightParams& f, double& stall_angle_deg) {
  v.number("mass", f.mass, above(0), "kg", "m (App. A)");
  v.number("wing_area", f.wing_area, above(0), "m^2", "A (App. A)");
  v.number("wing_span", f.wing_span, above(0), "m",
           "b, sets the aspect ratio (ours: starling span 0.37-0.42 m)");
  v.triple("inertia", f.inertia.roll, f.inertia.yaw, f.inertia.pitch, "kg m^2",
           "roll, yaw, pitch moments (ours: wings + body estimate)");
  v.number("lift_coefficient", f.lift_coefficient_trim, above(0), "",
           "C_L at trim (App. A, section 3.1)");
  v.number("drag_coefficient", f.drag_coefficient_trim, above(0), "", "C_D at trim (App. A)");
  v.angle("stall_angle", stall_angle_deg, {0, 45, true, true}, "alpha_0 of the stall blend (ours)");
  v.number("stall_sharpness", f.stall_sharpness, above(0), "1/rad",
           "M of the stall blend (Beard & McLain 2012)");
  v.number("usable_lift_fraction", f.usable_lift_fraction, {0, 1, true, false}, "",
           "share of C_L,max the controller commands (ours)");
  v.number("thrust", f.thrust, atLeast(0), "N", "k_power (App. A, eq. 23), along the airflow");
  v.number("min_speed", f.min_speed, atLeast(0), "m/s",
           "v_min (App. A): thrust raised below, < max_speed");
  v.number("max_speed", f.max_speed, above(0), "m/s", "v_max (App. A): thrust cut above");
  v.number("speed_band_gain", f.speed_band_gain, atLeast(0), "1/(m/s)",
           "thrust change per m/s outside the band (ours)");
  v.number("cruise_hold_time", f.cruise_hold_time, atLeast(0), "s",
           "speed hold: thrust gains m (v_cruise - v)/tau on top of the band's, floored at 0; "
           "0 = off, the paper's law (ours, after Hildenbrandt et al. 2010, tau about 1 s)");
  v.number("cruise_speed", f.cruise_speed, above(0), "m/s",
           "v_cruise of the speed hold (the paper's v_init and trim speed)");
  v.number("reaction_time", f.reaction_time, above(0), "s",
           "k_r: the bird turns at demand / k_r (App. A 0.25; 0.07 the author's program)");
  v.number("dynamic_stability", f.dynamic_stability, atLeast(0), "",
           "k_s (App. A): restoring-torque stiffness / servo stiffness at trim");
  v.number("attitude_bandwidth", f.attitude_bandwidth, above(0), "",
           "omega_n k_r of the attitude servo (ours); too high for dt is refused at load");
  v.number("attitude_damping", f.attitude_damping, above(0), "",
           "zeta of the attitude servo (ours: critical)");
  v.choice("attitude_servo", f.attitude_servo,
           "the servo's PD gains act on the substep's start (\"explicit\") or on its "
           "predicted end (\"implicit\", after the stable PD law of Tan et al. 2011: no step "
           "limit of its own, no ringing near it); ours");
  v.number("level_gain", f.level_gain, atLeast(0), "",
           "path-levelling pitch demand -gain gamma (ours)");
}

template <class V>
void socialKeys(V& v, Scene& s) {
  SocialParams& p = s.social;
  v.number("avoid", p.avoid, atLeast(0), "m",
           "k_avoid (App. A): away from the nearest visible bird, times 1/max(d, avoid_floor) "
           "(m^2 under avoid_falloff \"inverse_square\")");
  v.number("align", p.align, atLeast(0), "",
           "k_align (App. A): toward the neighbours' mean velocity");
  v.number("align_lead_time", p.align_lead_time, atLeast(0), "s",
           "integrating: the alignment term gains this times its own rate of change, a lead "
           "that damps the alignment loop (damping ratio 0.7 at 0.0255 with the defaults, 0.175 "
           "without) without slowing a flock that turns together; 0 = off (the paper and the "
           "author's program); ours, the default since stop 25");
  v.boolean("align_turn_commit", p.align_turn_commit,
            "integrating: a bird whose neighbours' heading lies behind it keeps turning the side "
            "it turns while that heading passes its tail (up to 3 pi/2 of turn), instead of "
            "reversing its turn (it needs saturating_target = true, the default, so that its "
            "heading target stays at the 90-degree limit instead of wrapping); false = the "
            "paper's bearing in (-pi, pi] (ours)");
  v.boolean("level_lead", p.level_lead,
            "integrating: the alignment lead differentiates the neighbours' bearing seen from the "
            "direction of motion, wings level, so the body's own rotation does not feed it (the "
            "term itself stays in bearing_frame); needs align_lead_time > 0; not with "
            "align_turn_commit (ours, off)");
  v.number("cohesion", p.cohesion, atLeast(0), "",
           "k_cohes (App. A): toward the neighbours' centroid");
  v.number("boundary", p.boundary, atLeast(0), "",
           "k_bound (App. A): toward the flock centroid times (B - n_i)/B");
  v.number("boundary_size", p.boundary_size, atLeast(0), "birds",
           "B (App. A); 0 turns the term off");
  v.integer("neighbors", s.neighbours, 0, kMaxNeighbours, "birds", "N_topo (App. A)");
  v.angle("fov", s.field_of_view_deg, between(0, 360),
          "field of view, full cone about the body forward (App. A)");
  v.number("radius", s.radius, above(0), "m",
           "R, visual radius for neighbours and n_i (section 3)");
  v.number("avoid_floor", p.avoid_floor, above(0), "m",
           "floor on d in the avoidance weight (ours: a body length)");
  v.number("avoid_radius", p.avoid_radius, atLeast(0), "m",
           "avoid the nearest visible bird only when closer than this; 0 = at any distance "
           "(paper eqs. 4-5; the author's safe_radius: 2)");
  v.choice("avoid_falloff", p.avoid_falloff,
           "how the avoidance weight falls with the distance d [m] to the nearest visible bird: "
           "\"inverse\", k_avoid/max(d, avoid_floor) (paper eqs. 4-5), or \"inverse_square\", "
           "k_avoid/max(d, avoid_floor)^2 (the author's program, with avoid_floor 1)");
  v.choice("boundary_centroid", p.boundary_centroid,
           "where a peripheral bird steers: the flock centroid C (paper section 2.6), the "
           "centroid of the birds it sees within R (ours) or of its k nearest visible birds "
           "(ours, after Hildenbrandt et al. 2010; a bird that sees none does not steer)");
  v.choice("boundary_weight", p.boundary_weight,
           "which birds are peripheral and how hard they steer: \"count\", k_bound (B - n_i)/B "
           "while n_i < B (paper eq. 20), or \"centrality\", k_bound C^2 with C the length of "
           "the mean unit vector to the k nearest visible birds (ours, after Hildenbrandt et al. "
           "2010)");
  v.choice("bearing_frame", p.bearing_frame,
           "where the terms measure bearings from: \"body\" the body axes; \"motion\" the "
           "direction of motion, wings level; \"flow\" the body axes turned onto the direction "
           "of motion, roll kept; \"trimmed\" the body axes pitched down by the angle of attack "
           "low-passed over trim_time; \"head\" a head held level, facing the body's heading "
           "and pitched to the flight path (ours; all but \"body\" take the angle of attack "
           "out of the pitch bearings, \"motion\" and \"head\" the bank too)");
  const std::string frame = std::string("bearing_frame = \"") + nameOf(p.bearing_frame) + "\"";
  v.appliesWhen(p.bearing_frame == BearingFrame::kTrimmed, "bearing_frame = \"trimmed\"",
                frame.c_str());
  v.number("trim_time", p.trim_time, above(0), "s",
           "bearing_frame \"trimmed\": time constant of the low-pass of the angle of attack the "
           "body axes are pitched down by (ours; only with that frame)");
  v.appliesWhen(true, "", "");
  v.boolean("boundary_in_view", p.boundary_in_view,
            "the boundary term acts only while the centre it steers to lies inside the bird's "
            "field of view (fov); a bird at the front of a flock flies on (ours, after "
            "Hildenbrandt et al. 2010's rear blind sector)");
  v.number("centrality_floor", p.centrality_floor, {0, 1, false, true}, "",
           "with \"centrality\": the weight is k_bound ((C - floor)/(1 - floor))^2 above the "
           "floor, 0 below (Hildenbrandt's border threshold: 0.35)");
  v.number("ground_band", p.ground_band, atLeast(0), "m",
           "pitch-up demand falling linearly over this band above the ground (ours)");
  v.number("ground_strength", p.ground_strength, atLeast(0), "rad",
           "the ground band's demand at the ground (ours)");
  v.number("ceiling_band", p.ceiling_band, atLeast(0), "m",
           "pitch-down demand over this band under the ceiling (ours)");
  v.number("ceiling_strength", p.ceiling_strength, atLeast(0), "rad",
           "the ceiling band's demand at the ceiling (ours)");
  v.choice("targets", p.targets,
           "how the summed terms T become the demand: \"integrating\" (the author's program: T "
           "is added every 5 ms to an absolute heading target and a leaky pitch target, and the "
           "bird turns at (target - heading)/k_r) or \"literal\" (paper eqs. 17-19 as written: "
           "the path turns at T/k_r); see \"The Flock2 perception\"");
  v.number("target_step", p.integrator.target_step, above(0), "s",
           "integrating: T is an increment per this much time (the author's 5 ms step), scaled "
           "by dt/target_step");
  v.number("pitch_decay_time", p.integrator.pitch_decay_time, above(0), "s",
           "integrating: the pitch target decays toward level with this time constant (the "
           "author's x0.95 per 5 ms step)");
  v.number("heading_decay_time", p.integrator.heading_decay_time, atLeast(0), "s",
           "integrating: the heading target decays toward the heading with this time constant, "
           "which damps the alignment loop; 0 = never (the author's program; ours)");
  v.boolean("saturating_target", p.integrator.saturating_sum,
            "integrating: the heading target's new lead is its last lead plus the increment, "
            "held at max_heading_error, instead of the author's wrapped sum, under which a target "
            "90 degrees ahead that gains more than 90 degrees lands on the other side; false = "
            "the author's sum, refused with align_turn_commit (ours, the default since stop 26)");
  v.angle("max_heading_error", s.max_heading_error_deg, {0, 180, false, true},
          "integrating: the heading target stays within this of the heading, so it cannot wind "
          "up (ours)");
  v.angle("pitch_target_min", s.pitch_target_min_deg, between(-90, 0),
          "integrating: lower limit of the pitch target (the author's pitch_min)");
  v.angle("pitch_target_max", s.pitch_target_max_deg, between(0, 90),
          "integrating: upper limit of the pitch target (the author's pitch_max)");
  v.number("perception_delay", s.perception_delay, between(0, 1), "s",
           "vision delay: a bird acts on the social terms it formed this long ago, a whole "
           "number of substeps; 0 = none (the paper's model; it cites 76 ms, Pomeroy 1977)");
}

template <class V>
void reynoldsKeys(V& v, ReynoldsParams& r) {
  v.number("avoid", r.avoid, atLeast(0), "N", "R_avoid (App. A)");
  v.number("align", r.align, atLeast(0), "N s/m", "R_align (App. A)");
  v.number("cohesion", r.cohesion, atLeast(0), "N/m", "R_cohes (App. A)");
  v.number("min_speed", r.min_speed, atLeast(0), "m/s",
           "speed floor (section 3.1), < [flight] max_speed");
  v.number("altitude_accel", r.altitude_accel, atLeast(0), "m/s^2",
           "vertical push in the ground and ceiling bands (ours)");
}

template <class V>
void flockKeys(V& v, FlockSpawn& f) {
  v.integer("count", f.count, 1, 2'000'000, "birds", "birds in this group");
  v.choice("shape", f.shape, "the spawn region: uniform in a sphere or in a box");
  v.vec3("center", f.center, "m", "centre of the spawn region");
  v.number("radius", f.radius, above(0), "m", "ball radius");
  v.vec3("size", f.size, "m", "box edges");
  v.number("speed", f.speed, above(0), "m/s", "initial speed, level (v_init, App. A)");
  v.number("heading", f.heading, between(-360, 360), "degrees",
           "mean initial heading: 0 = +x, 90 = +z");
  v.angle("heading_spread", f.heading_spread, between(0, 360),
          "headings uniform in heading +- spread/2 (360 = random)");
}

template <class V>
void obstacleKeys(V& v, ObstacleSpec& o) {
  v.choice("shape", o.shape,
           "primitives are centred on `position` (cylinders and capsules along y before "
           "`rotation`); \"mesh\" reads `mesh`");
  const bool mesh = o.shape == ObstacleKind::kMesh;
  // What decides which keys apply, for the message about one that does not.
  const std::string current = std::string("shape = \"") + nameOf(o.shape) + "\"";
  v.appliesWhen(mesh, "shape = \"mesh\"", current.c_str());
  v.path("mesh", o.mesh,
         "a file assimp reads (OBJ, glTF/GLB, STL, PLY, FBX, ...); relative to the scene file's "
         "folder (to the working folder with `--set`); checked when the scene loads");
  v.boolean("convex", o.convex,
            "mesh: collide with its convex hull (btConvexHullShape) instead of its triangles "
            "(btBvhTriangleMeshShape)");
  v.vec3("scale", o.scale, "", "mesh: per-axis scale, applied before rotation");
  v.appliesWhen(o.shape == ObstacleKind::kBox, "shape = \"box\"", current.c_str());
  v.vec3("size", o.size, "m", "box edge lengths");
  v.appliesWhen(!mesh && o.shape != ObstacleKind::kBox, "a sphere, cylinder or capsule",
                current.c_str());
  v.number("radius", o.radius, above(0), "m", "sphere, cylinder, capsule radius");
  v.appliesWhen(o.shape == ObstacleKind::kCylinder || o.shape == ObstacleKind::kCapsule,
                "a cylinder or capsule", current.c_str());
  v.number("height", o.height, above(0), "m",
           "cylinder, capsule total height (capsule: caps included, at least 2 radius)");
  v.appliesWhen(true, "", "");
  v.vec3("position", o.position, "m", "primitive centre, or where the mesh origin goes");
  v.vec3("rotation", o.rotation, "degrees", "about world x, then y, then z");
}

template <class V>
void avoidanceKeys(V& v, Scene& s) {
  v.number("look_ahead", s.avoidance.look_ahead, above(0), "m",
           "L: how far ahead obstacles are seen (ours: 2 s at 10 m/s, twice the 9 m radius of "
           "a 64 degree banked turn)");
  v.angle("ray_angle", s.avoidance_ray_angle_deg, {0, 90, false, true},
          "the ray fan: one ray along the motion, four at this angle (left, right, up, down) "
          "(ours)");
  v.number("strength", s.avoidance.strength, atLeast(0), "",
           "k_obstacle: demand = k (1 - d/L) times yaw/pitch of the escape direction; 0 turns "
           "avoidance off");
}

template <class V>
void predatorKeys(V& v, PredatorSpawn& p) {
  v.vec3("position", p.position, "m", "start, inside the world and above the ground");
  v.number("heading", p.heading, between(-360, 360), "degrees",
           "initial heading, level: 0 = +x, 90 = +z");
  v.number("speed", p.speed, above(0), "m/s", "initial speed");
}

template <class V>
void huntKeys(V& v, HuntParams& h) {
  v.choice("target", h.target,
           "whom a chase goes for: nearest to the predator, farthest from the flock centroid "
           "(peripheral), or with the largest distance to its nearest visible neighbour "
           "(isolated; birds with none first)");
  v.number("cruise_height", h.cruise_height, between(-1e4, 1e4), "m",
           "cruise this far above the flock centroid");
  v.number("cruise_radius", h.cruise_radius, above(0), "m",
           "horizontal radius of the cruising circle");
  v.number("cruise_time", h.cruise_time, atLeast(0), "s", "cruise this long before each chase");
  v.number("chase_time", h.chase_time, above(0), "s", "give a chase up after this long");
  v.number("strike_distance", h.strike_distance, above(0), "m",
           "a chase becomes a strike closer than this");
  v.number("strike_time", h.strike_time, above(0), "s",
           "a strike that has not caught by then is a miss (also beyond 2 strike_distance)");
  v.number("catch_radius", h.catch_radius, above(0), "m",
           "a strike within this distance of its target is a catch (ours: half the falcon's "
           "span), < strike_distance");
  v.number("recover_time", h.recover_time, atLeast(0), "s",
           "climb away (about 20 degrees) this long after a catch or a miss, then cruise");
  v.number("chase_gain", h.chase_gain, above(0), "",
           "turn demand per radian of aim error while chasing (aim: the target's position plus "
           "up to lead_time of its motion)");
  v.number("strike_gain", h.strike_gain, above(0), "",
           "turn demand per radian of aim error while striking");
  v.number("lead_time", h.lead_time, atLeast(0), "s", "the most a predator leads its target");
}

template <class V>
void escapeKeys(V& v, Scene& s) {
  v.number("detection_radius", s.escape.detection_radius, above(0), "m",
           "D: a bird reacts to a predator closer than this (ours: 3 R)");
  v.angle("fov", s.escape_fov_deg, between(0, 360),
          "cone in which a bird sees a predator (ours: all round; 290 uses the social field of "
          "view)");
  v.number("strength", s.escape.strength, atLeast(0), "",
           "k_escape: demand = k (1 - d/D) times yaw/pitch of the direction away from the "
           "nearest predator");
}

template <class V>
void renderKeys(V& v, RenderSettings& r) {
  v.integer("width", r.width, 16, kMaxImageEdge, "pixels", "image width (`--size WxH`)");
  v.integer("height", r.height, 16, kMaxImageEdge, "pixels", "image height");
  v.number("fps", r.fps, {0, 1000, true, false}, "frames per simulated second",
           "`--fps`; one frame every round(1/(fps dt)) steps");
  v.integer("samples", r.samples, 0, 16, "per pixel", "multisampling (0 = off)");
  v.choice("look", r.look,
           "the starling mesh, lit, or the paper's Fig. 7 darts: flat triangles in the wing "
           "plane, darker the more they face the camera, so banking shows (`--look`)");
  v.choice("colour", r.colour,
           "plain; boundary (birds the boundary term acts on, in the paper's orange); "
           "acceleration (|angular acceleration| on a ramp from 0 to acceleration_max, with a "
           "legend); reacting (birds reacting to a predator, red); bank (each bird's bank angle, "
           "blue for the left wing down, grey level, red for the right wing down, from -bank_max "
           "to +bank_max, with a legend: the bank bands that cross the flock) (`--colour`)");
  v.number("acceleration_max", r.acceleration_max, above(0), "rad/s^2",
           "top of the acceleration ramp");
  v.angle("bank_max", r.bank_max, {0, 180, true, false},
          "the bank ramp's ends, -bank_max and +bank_max (bank: the roll of the up axis about "
          "the forward axis, as flock2 analyze's kymograph)");
  v.number("bird_scale", r.bird_scale, {0, 1000, true, false}, "",
           "birds (and predators) drawn this many times life size, so single birds show at "
           "flock distances");
  v.path("bird_mesh", r.bird_mesh,
         "any mesh assimp reads, relative to the scene file's folder; default the project's "
         "meshes/starling.obj; checked when the scene loads with rendering on");
  v.path("predator_mesh", r.predator_mesh, "the same for predators; default meshes/falcon.obj");
  v.choice("camera", r.camera,
           "fixed (position, target), orbit (around the flock centroid) or follow (behind the "
           "centroid along the flock's mean horizontal velocity) (`--camera`)");
  v.vec3("position", r.position, "m", "the fixed camera's eye");
  v.vec3("target", r.target, "m", "the fixed camera's target");
  v.angle("fov", r.fov, {0, 180, true, true}, "vertical field of view");
  v.number("distance", r.distance, above(0), "m",
           "orbit radius, or follow distance, from the centroid");
  v.number("elevation", r.elevation, between(-1e4, 1e4), "m",
           "orbit / follow camera height above the centroid");
  v.number("orbit_period", r.orbit_period, above(0), "s",
           "one orbit takes this long (simulated time)");
}

template <class V>
void outputKeys(V& v, OutputSettings& o) {
  v.number("series_interval", o.series_interval, above(0), "s",
           "time-series row interval, at least dt");
  v.boolean("final_state", o.final_state, "write every bird's final state");
  v.boolean("energy", o.energy,
            "write energy.csv (flock means) and energy_birds.csv (per bird) over the window");
  v.boolean("spectrum", o.spectrum, "run the frequency analysis (paper section 3.2)");
  v.integer("spectrum_window", o.spectrum_window, 8, 1 << 16, "samples", "STFT window N (App. A)");
  v.integer("spectrum_hop", o.spectrum_hop, 1, 1 << 16, "samples",
            "samples between transforms (ours)");
  v.number("event_threshold", o.event_threshold, above(0), "",
           "spectral event: smoothed SE this far above its trend line (1 %, Fig. 8)");
  v.integer("trajectory_every", o.trajectory_every, 0, kMaxCount, "steps",
            "write every bird's state every N steps (0 = never)");
  v.choice("trajectory_format", o.trajectory_format,
           "the trajectory's file: \"csv\", trajectory.csv (10 significant digits, about 190 "
           "bytes per bird and frame), or \"h5md\", trajectory.h5 (HDF5 in the H5MD layout, "
           "\"Trajectories in HDF5\" above: every digit, about 61 bytes)");
  v.boolean("render", o.render,
            "write frames/frame_NNNNN.png as [render] says (then `flock2 run` makes video.mp4)");
  v.number("cluster_distance", o.cluster_distance, above(0), "m",
           "birds this close are linked into clusters (ours: R/2)");
  v.integer("min_subflock", o.min_subflock, 1, kMaxCount, "birds",
            "clusters this large count as sub-flocks");
  v.number("close_distance", o.close_distance, above(0), "m",
           "a nearest neighbour under this counts as close");
  v.boolean("observables", o.observables,
            "write the field observables of the flock to observables.csv (the rows of "
            "`flock2 analyze`)");
  v.number("observables_interval", o.observables_interval, above(0), "s",
           "observables.csv row interval, from settle_time on (ours)");
  v.number("checkpoint_every", o.checkpoint_every, atLeast(0), "s",
           "write checkpoint.bin (the run's whole state, for `flock2 run --resume`) every this "
           "much simulated time, a whole number of steps; 0 = only when interrupted");
}

// Every table in file order, with what the reference says of it.
template <class V>
void visitScene(V& v, Scene& s) {
  v.table("simulation", "Time stepping, the model and the seed.",
          [&](auto& t) { simulationKeys(t, s.simulation); });
  v.table("world", "Bounds, wrap-around, air and ground.", [&](auto& t) { worldKeys(t, s.world); });
  v.table("flight",
          "The birds' flight (`plugin/include/flock2/flight/flight_params.hpp`); air density "
          "and gravity are `[world]`'s.",
          [&](auto& t) { flightKeys(t, s.flight, s.stall_angle_deg); });
  v.table("social",
          "The Flock2 perception (`plugin/include/flock2/social/social_params.hpp`; \"The Flock2 "
          "perception\" below).",
          [&](auto& t) { socialKeys(t, s); });
  v.table("reynolds", "The Reynolds baseline's forces, used when `model = \"reynolds\"`.",
          [&](auto& t) { reynoldsKeys(t, s.reynolds); });
  v.array("flock", "One table per group of birds; at least one.", s.flocks,
          [&](auto& t, FlockSpawn& f) { flockKeys(t, f); });
  v.array("obstacle",
          "One table per static obstacle (`plugin/include/flock2/world/obstacle_field.hpp`). A "
          "key that does not apply to the shape (a sphere's `size`) is an error. The ground "
          "stays a finite box (`[world] ground`); a terrain mesh is an `[[obstacle]]` on top.",
          s.obstacles, [&](auto& t, ObstacleSpec& o) { obstacleKeys(t, o); });
  v.table("avoidance",
          "Obstacle avoidance of birds and predators "
          "(`plugin/include/flock2/world/obstacle_avoidance.hpp`).",
          [&](auto& t) { avoidanceKeys(t, s); });
  v.array("predator",
          "One table per predator; they fly with `[predator_flight]` and hunt by `[hunt]`.",
          s.predators, [&](auto& t, PredatorSpawn& p) { predatorKeys(t, p); });
  v.table("predator_flight",
          "The keys of `[flight]`, with a peregrine falcon's defaults (`falconFlightParams()` in "
          "`plugin/include/flock2/world/hunter.hpp`): mass 0.8 kg (between males, about 0.6 kg, "
          "and females, about 0.95 kg), span 1.0 m, wing area 0.12 m^2 (aspect ratio 8.3); ours: "
          "trim at 15 m/s (C_L 0.474), L/D 8 (C_D 0.0593), thrust 0.981 N (the trim drag), "
          "speed band [8, 30] m/s, inertia scaled from the starling's by m b^2 (x69).",
          [&](auto& t) { flightKeys(t, s.predator_flight, s.predator_stall_angle_deg); });
  v.table("hunt",
          "How predators hunt (`HuntParams`; ours, after descriptions of peregrines attacking "
          "starling flocks: they wait above, dive at one bird, and often miss). States cycle "
          "cruise, chase, strike, recover. A caught bird is counted, not removed.",
          [&](auto& t) { huntKeys(t, s.hunt); });
  v.table("escape",
          "The prey's reaction to predators "
          "(`plugin/include/flock2/world/predator_escape.hpp`).",
          [&](auto& t) { escapeKeys(t, s); });
  v.table("render",
          "Frames of `flock2 render`, or of `flock2 run` with `output.render = true`. Birds are "
          "drawn at their periodic image nearest the flock centroid; every other collision "
          "object from its Bullet shape, the ground as a checkered plane.",
          [&](auto& t) { renderKeys(t, s.render); });
  v.table("output", "What a run records (\"Outputs of `flock2 run`\" below).",
          [&](auto& t) { outputKeys(t, s.output); });
}

}  // namespace flock2::schema
