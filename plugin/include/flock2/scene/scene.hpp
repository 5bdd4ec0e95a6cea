#pragma once
// A scene: everything an experiment is, as written in its TOML file with defaults filled in.
// This is the description; runtime parameter sets (FlightParams, NeighbourParams, ...) are
// built from it once. Angles are kept in degrees as written, so a resolved scene reproduces a
// run bit for bit.

#include <cstdint>
#include <string>
#include <vector>

#include "flock2/flight/flight_params.hpp"
#include "flock2/neighbours/neighbourhood.hpp"
#include "flock2/neighbours/periodic_box.hpp"
#include "flock2/social/flock2_perception.hpp"
#include "flock2/social/reynolds_perception.hpp"
#include "flock2/social/social_params.hpp"
#include "flock2/world/hunter.hpp"
#include "flock2/world/obstacle_avoidance.hpp"
#include "flock2/world/predator_escape.hpp"

namespace flock2 {

/// [simulation] model: which flocking model flies the birds.
enum class SceneModel {
  kFlock2,    ///< "flock2": the paper's orientation-based model
  kReynolds,  ///< "reynolds": the force-based baseline (section 3.1)
};
/// [output] trajectory_format: how the trajectory is written.
enum class TrajectoryFormat {
  kCsv,   ///< "csv": trajectory.csv, one row per bird and frame, 10 significant digits
  kH5md,  ///< "h5md": trajectory.h5, HDF5 in the H5MD layout, doubles, compressed
};
/// [simulation] steering of the Flock2 model.
enum class SceneSteering {
  kTorque,     ///< "torque": this project's model, forces and a torque (the default)
  kKinematic,  ///< "kinematic": the velocity is rotated directly, as in the author's program
};
/// [[flock]] shape of a spawn region.
enum class SpawnShape {
  kBall,  ///< "ball": uniform in a sphere
  kBox,   ///< "box": uniform in a box
};
/// [[obstacle]] shape.
enum class ObstacleKind { kBox, kSphere, kCylinder, kCapsule, kMesh };
/// [render] look of the birds.
enum class RenderLook {
  kMesh,  ///< "mesh": the starling mesh, lit
  kDart,  ///< "dart": the paper's Fig. 7 darts
};
/// [render] colour of the birds.
enum class RenderColour {
  kPlain,         ///< "plain"
  kBoundary,      ///< "boundary": birds the boundary term acts on, in the paper's orange
  kAcceleration,  ///< "acceleration": |angular acceleration| on a colour ramp, with a legend
  kReacting,      ///< "reacting": birds reacting to a predator
  kBank,          ///< "bank": the signed bank angle on a diverging ramp, with a legend
};
/// [render] camera.
enum class CameraMode {
  kFixed,   ///< "fixed": position, target
  kOrbit,   ///< "orbit": around the flock centroid
  kFollow,  ///< "follow": behind the flock centroid, along the flock's mean velocity
};

/// [simulation]: time stepping and the random seed.
struct SimulationSettings {
  double dt = 0.005;         ///< substep [s], Appendix A (5 ms)
  double duration = 60.0;    ///< simulated time [s]
  double settle_time = 5.0;  ///< time before measurements count [s], Appendix A
  std::uint64_t seed = 1;    ///< random seed of the spawns
  SceneModel model = SceneModel::kFlock2;
  /// Flock2 only. See docs/design.md, "The Reynolds baseline" and "Reading the paper's
  /// perception equations".
  SceneSteering steering = SceneSteering::kTorque;
};

/// [world]: bounds, wrap-around, air and ground.
struct WorldSettings {
  Vec3 min{-100.0, 0.0, -100.0};  ///< bounds [m]; paper section 3: a 200 m region
  Vec3 max{100.0, 150.0, 100.0};  ///< bounds [m]; max.y is the ceiling
  bool wrap = true;               ///< horizontal wrap-around in x and z, paper section 3
  Vec3 wind = Vec3::Zero();       ///< uniform wind [m/s]
  bool ground = true;             ///< a finite static ground box under the bounds
  double ground_height = 0.0;     ///< [m], world y of the ground surface
  double air_density = 1.225;     ///< rho [kg/m^3], Appendix A; for birds and predators
  double gravity = 9.8;           ///< g [m/s^2], Appendix A, along -y
};

/// One [[flock]] entry: where a group of birds starts and how it flies off.
struct FlockSpawn {
  std::int64_t count = 1000;  ///< birds
  SpawnShape shape = SpawnShape::kBall;
  Vec3 center{0.0, 75.0, 0.0};  ///< [m]
  double radius = 30.0;         ///< ball radius [m]
  Vec3 size{60.0, 30.0, 60.0};  ///< box edge lengths [m]
  double speed = 10.0;          ///< initial speed [m/s], v_init Appendix A; velocity level
  double heading = 0.0;         ///< mean initial heading [deg], 0 = +x, 90 = +z
  double heading_spread = 0.0;  ///< headings uniform in heading +- spread/2 [deg]
};

/// One [[obstacle]] entry: a static primitive or mesh. Primitives are centred on `position`;
/// cylinders and capsules stand along y before `rotation`.
struct ObstacleSpec {
  ObstacleKind shape = ObstacleKind::kBox;
  /// Mesh file (any format assimp reads). Relative paths are taken from the scene file's folder
  /// and stored absolute, so a resolved scene runs from anywhere.
  std::string mesh;
  bool convex = false;           ///< mesh: collide with its convex hull instead of its triangles
  Vec3 size{10.0, 10.0, 10.0};   ///< box edge lengths [m]
  double radius = 3.0;           ///< sphere, cylinder, capsule radius [m]
  double height = 30.0;          ///< cylinder, capsule total height [m]
  Vec3 position = Vec3::Zero();  ///< [m]: primitive centre, or where the mesh origin goes
  Vec3 rotation = Vec3::Zero();  ///< [deg] about x, then y, then z (world axes)
  Vec3 scale{1.0, 1.0, 1.0};     ///< mesh scale per axis, applied before rotation
};

/// One [[predator]] entry: where a predator starts. Its flight is [predator_flight], its
/// behaviour [hunt].
struct PredatorSpawn {
  Vec3 position{0.0, 110.0, -60.0};  ///< [m]
  double heading = 0.0;              ///< [deg], 0 = +x, 90 = +z
  double speed = 15.0;               ///< [m/s]
};

/// [render]: how frames of a run are drawn (flock2 render, or output.render in flock2 run).
struct RenderSettings {
  std::int64_t width = 1280;  ///< [pixels]
  std::int64_t height = 720;  ///< [pixels]
  double fps = 25.0;          ///< frames per simulated second
  std::int64_t samples = 4;   ///< multisampling per pixel (0 = off)
  RenderLook look = RenderLook::kMesh;
  RenderColour colour = RenderColour::kPlain;
  double acceleration_max = 50.0;  ///< top of the acceleration ramp [rad/s^2]
  double bank_max = 45.0;          ///< the bank ramp runs from -bank_max to +bank_max [deg]
  double bird_scale = 3.0;         ///< birds drawn this many times life size, to show at distance
  /// Bird and predator meshes; relative paths from the scene file's folder, stored absolute.
  /// Defaults: this project's meshes/starling.obj and meshes/falcon.obj.
  std::string bird_mesh;
  std::string predator_mesh;
  CameraMode camera = CameraMode::kOrbit;
  Vec3 position{0.0, 60.0, -180.0};  ///< fixed camera eye [m]
  Vec3 target{0.0, 50.0, 0.0};       ///< fixed camera target [m]
  double fov = 50.0;                 ///< vertical field of view [deg]
  double distance = 150.0;           ///< orbit radius / follow distance from the centroid [m]
  double elevation = 15.0;           ///< orbit / follow: camera height above the centroid [m]
  double orbit_period = 60.0;        ///< orbit: one turn takes this long [s]
};

/// [output]: what a run records.
struct OutputSettings {
  double series_interval = 0.1;        ///< time-series row interval [s]
  bool final_state = true;             ///< write every bird's final state
  bool energy = false;                 ///< write the energy analysis over [settle_time, duration]
  bool spectrum = false;               ///< run the frequency analysis (paper section 3.2)
  std::int64_t spectrum_window = 512;  ///< STFT window N [samples], Appendix A
  std::int64_t spectrum_hop = 8;       ///< samples between transforms (see SpectrumParams::hop)
  double event_threshold = 0.01;  ///< spectral events: SE this far above its trend (1 %, Fig. 8)
  std::int64_t trajectory_every = 0;  ///< write every bird's state every N steps (0 = never)
  /// The trajectory's file: trajectory.csv or trajectory.h5 (io/h5md_writer.hpp).
  TrajectoryFormat trajectory_format = TrajectoryFormat::kCsv;
  bool render = false;  ///< write frames/ (PNG) as [render] says
  /// Birds this close [m] are linked into one cluster. Ours: 5 m, half the visual radius R and
  /// about twice the 2-3 m nearest-neighbour spacing these flocks settle at.
  double cluster_distance = 5.0;
  std::int64_t min_subflock = 10;  ///< clusters of at least this many birds count as sub-flocks
  double close_distance = 0.2;     ///< nearest neighbour closer than this [m] counts as close
  /// Write the field observables of the flock (FieldObservables) to observables.csv, the same
  /// rows `flock2 analyze` writes, every observables_interval from settle_time on.
  bool observables = false;
  double observables_interval = 1.0;  ///< [s] (ours: 1 s, about 0.1 s of analysis at 5,000 birds)
  /// Write the run's whole state to checkpoint.bin every this much simulated time [s] (a whole
  /// number of steps; 0 = only when interrupted), so `flock2 run --resume` can continue it.
  double checkpoint_every = 0.0;
};

/// A whole scene. Angles in degrees, as in the file.
struct Scene {
  std::string source;                  ///< the file it came from (for messages), or "" if built
  std::vector<std::string> overrides;  ///< the --set strings applied to it, in order
  /// What the loader accepted but doubts ("file:line:col: [table] key: ..."), for the caller
  /// to print: an angle that looks like radians, a settle time moved for a short --set run.
  std::vector<std::string> warnings;
  SimulationSettings simulation;
  WorldSettings world;
  /// stall_angle unused here (see stall_angle_deg); air_density and gravity are [world]'s.
  FlightParams flight;
  double stall_angle_deg = 15.0;  ///< [flight] stall_angle [deg]
  SocialParams social;
  ReynoldsParams reynolds;              ///< [reynolds], used when model = "reynolds"
  std::int64_t neighbours = 7;          ///< [social] neighbors, N_topo, Appendix A
  double field_of_view_deg = 290;       ///< [social] fov, full cone [deg], Appendix A
  double radius = 10.0;                 ///< [social] radius R [m], section 3
  double max_heading_error_deg = 90.0;  ///< [social] max_heading_error [deg] (integrating)
  double pitch_target_min_deg = -40.0;  ///< [social] pitch_target_min [deg] (integrating)
  double pitch_target_max_deg = 20.0;   ///< [social] pitch_target_max [deg] (integrating)
  double perception_delay = 0.0;        ///< [social] perception_delay [s], whole substeps
  std::vector<FlockSpawn> flocks;
  std::vector<ObstacleSpec> obstacles;  ///< [[obstacle]]
  /// [avoidance]: obstacle avoidance of birds and predators (angles as radians here; the file's
  /// ray_angle is in degrees, kept in avoidance_ray_angle_deg).
  ObstacleAvoidanceParams avoidance;
  double avoidance_ray_angle_deg = 25.0;
  std::vector<PredatorSpawn> predators;                 ///< [[predator]]
  FlightParams predator_flight = falconFlightParams();  ///< [predator_flight]
  double predator_stall_angle_deg = 15.0;               ///< [predator_flight] stall_angle [deg]
  HuntParams hunt;                                      ///< [hunt]
  /// [escape]: prey reaction (field_of_view here in radians; the file's fov in degrees below).
  PredatorEscapeParams escape;
  double escape_fov_deg = 360.0;
  RenderSettings render;  ///< [render]
  OutputSettings output;

  /// Total birds over all [[flock]] entries.
  std::int64_t birdCount() const;
  /// Runtime parameter sets, converted once (degrees -> radians).
  FlightParams flightParams() const;
  /// The predators' flight parameters (degrees -> radians).
  FlightParams predatorFlightParams() const;
  /// Obstacle avoidance and escape parameters (degrees -> radians).
  ObstacleAvoidanceParams avoidanceParams() const;
  PredatorEscapeParams escapeParams() const;
  NeighbourParams neighbourParams() const;
  /// The social parameters with the integrator's angles converted (degrees -> radians).
  SocialParams socialParams() const;
  PeriodicBox periodicBox() const;
  AltitudeLimits altitudeLimits() const;
};

}  // namespace flock2
