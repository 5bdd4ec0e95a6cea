#include "scene_checks.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "flock2/flight/attitude_controller.hpp"
#include "flock2/flight/flight_model.hpp"
#include "flock2/world/triangle_mesh.hpp"

namespace flock2::schema {
namespace {

// The attitude servo must be integrable at the substep (attitudeStepCheck): a scene whose
// bandwidth is too high for its dt would only go non-finite some steps into the run.
void checkAttitudeStep(const FlightModel& model, double dt, const TableReader& flight,
                       const TableReader& sim, Context& ctx) {
  const AttitudeStepCheck c = attitudeStepCheck(model, dt);
  if (c.stable()) return;
  char limits[160];
  std::snprintf(limits, sizeof limits, "lower attitude_bandwidth below %.3g or dt below %.3g s",
                c.max_bandwidth, c.max_dt);
  // The implicit servo steps only the weathercock torque explicitly: name it when it would do.
  std::string implicit_hint;
  if (model.params().attitude_servo == AttitudeServo::kExplicit) {
    FlightParams p = model.params();
    p.attitude_servo = AttitudeServo::kImplicit;
    if (attitudeStepCheck(FlightModel(p), dt).stable())
      implicit_hint = ", or set attitude_servo = \"implicit\"";
  }
  ctx.error(flight.whereOf("attitude_bandwidth"),
            flight.label("attitude_bandwidth") + fmt(model.params().attitude_bandwidth) +
                " at dt " + fmt(dt) + " s (" + sim.whereOf("dt") +
                ") is too fast for the step to integrate: the attitude servo's stiffest mode, " +
                fmt(std::round(c.omega * 10) / 10) + " rad/s at max_speed, times dt is " +
                fmt(std::round(c.omega_dt * 1000) / 1000) + ", above the stable " +
                fmt(std::round(c.limit * 1000) / 1000) + "; " + limits + implicit_hint);
}

}  // namespace

// Checks that need several keys at once.
namespace {

void checkCombinations(Scene& s, Context& ctx, TableReader& sim, TableReader& world,
                       TableReader& flight, TableReader& output, std::vector<TableReader>& flocks) {
  const WorldSettings& w = s.world;
  for (int a = 0; a < 3; ++a) {
    if (!(w.min[a] < w.max[a])) {
      ctx.error(world.whereOf("max"), world.label("max") +
                                          "every component of max must exceed "
                                          "min (the bounds are empty along " +
                                          std::string(1, "xyz"[a]) + ")");
    }
  }
  if (w.wrap &&
      (w.max.x() - w.min.x() < 2 * s.radius + 1 || w.max.z() - w.min.z() < 2 * s.radius + 1)) {
    ctx.error(world.whereOf("wrap"), world.label("wrap") +
                                         "a wrapped world must be at least 2 R + "
                                         "1 m wide in x and z (R = [social] radius = " +
                                         fmt(s.radius) +
                                         " m); widen the bounds or set wrap = false");
  }
  if (w.ground && (w.ground_height < w.min.y() || w.ground_height >= w.max.y())) {
    ctx.error(world.whereOf("ground_height"),
              world.label("ground_height") + "must lie in [min.y, max.y) of the bounds");
  }
  SimulationSettings& sm = s.simulation;
  if (sm.settle_time >= sm.duration) {
    if (sim.fromOverride("duration") && !sim.fromOverride("settle_time")) {
      // A short run asked for on the command line (--set simulation.duration=2): the averages
      // start halfway instead, said in one line.
      const double settle = 0.5 * sm.duration;
      ctx.warn("--set simulation.duration=" + fmt(sm.duration),
               "shorter than the scene's settle_time (" + fmt(sm.settle_time) + " s, " +
                   sim.whereOf("settle_time") + "); settle_time " + fmt(settle) +
                   " s (half the run) is used; --set simulation.settle_time=... to choose");
      sm.settle_time = settle;
    } else {
      ctx.error(sim.whereOf("settle_time"),
                sim.label("settle_time") + "must be shorter than duration (" + fmt(sm.duration) +
                    " s, " + sim.whereOf("duration") +
                    "); lower settle_time or raise duration (e.g. --set simulation.settle_time=" +
                    fmt(0.5 * sm.duration) + ")");
    }
  }
  if (sm.dt > sm.duration) {
    ctx.error(sim.whereOf("dt"), sim.label("dt") + "must not exceed duration");
  }
  if (s.output.series_interval < sm.dt) {
    ctx.error(output.whereOf("series_interval"),
              output.label("series_interval") + "must be at least dt (" + fmt(sm.dt) + " s)");
  }
  if (sm.model == SceneModel::kReynolds && sm.steering != SceneSteering::kTorque) {
    ctx.error(sim.whereOf("steering"), sim.label("steering") +
                                           "applies to model = \"flock2\" "
                                           "only; remove it for the Reynolds model");
  }
  if (sm.model == SceneModel::kReynolds && s.reynolds.min_speed >= s.flight.max_speed) {
    ctx.error(ctx.file, "[reynolds] min_speed must be below [flight] max_speed (" +
                            fmt(s.flight.max_speed) + " m/s)");
  }
  if (s.flight.min_speed >= s.flight.max_speed) {
    ctx.error(flight.whereOf("min_speed"), flight.label("min_speed") + "must be below max_speed (" +
                                               fmt(s.flight.max_speed) + " m/s)");
  } else {
    try {
      checkAttitudeStep(FlightModel(s.flightParams()), s.simulation.dt, flight, sim, ctx);
    } catch (const std::invalid_argument& e) {
      ctx.error(flight.whereOf("mass"), std::string("[flight] ") + e.what());
    }
  }
  if (s.flocks.empty()) {
    ctx.error(ctx.file, "a scene needs at least one [[flock]] table (count, shape, center, ...)");
  }
  const double floor_y = w.ground ? w.ground_height : w.min.y();
  for (std::size_t i = 0; i < s.flocks.size(); ++i) {
    const FlockSpawn& f = s.flocks[i];
    const Vec3 half = f.shape == SpawnShape::kBall ? Vec3::Constant(f.radius) : Vec3(0.5 * f.size);
    const Vec3 lo = f.center - half, hi = f.center + half;
    TableReader& r = flocks[i];
    if (lo.y() < floor_y || hi.y() > w.max.y()) {
      ctx.error(r.whereOf("center"), r.label("center") + "the spawn region (y " + fmt(lo.y()) +
                                         " to " + fmt(hi.y()) +
                                         " m) must lie between the ground (" + fmt(floor_y) +
                                         " m) and the ceiling (" + fmt(w.max.y()) + " m)");
    }
    if (!w.wrap &&
        (lo.x() < w.min.x() || hi.x() > w.max.x() || lo.z() < w.min.z() || hi.z() > w.max.z())) {
      ctx.error(r.whereOf("center"), r.label("center") +
                                         "the spawn region leaves the bounds in x "
                                         "or z, which only a wrapped world allows");
    }
    if (f.shape == SpawnShape::kBox && (f.size.minCoeff() <= 0)) {
      ctx.error(r.whereOf("size"), r.label("size") + "every edge must be > 0 m");
    }
  }
  if (s.birdCount() > 2'000'000) {
    ctx.error(ctx.file, "more than 2,000,000 birds in all [[flock]] tables");
  }
}

// Obstacles and predators: shape-specific keys, mesh files, spawns inside the world.
void checkWorldObjects(const Scene& s, Context& ctx, TableReader& sim, TableReader& predator_flight,
                       TableReader& hunt, std::vector<TableReader>& obstacles,
                       std::vector<TableReader>& predators) {
  if (s.simulation.model == SceneModel::kReynolds &&
      (!s.obstacles.empty() || !s.predators.empty())) {
    ctx.error(sim.whereOf("model"), sim.label("model") +
                                        "obstacles and predators steer by turn "
                                        "demands, which the Reynolds baseline does not use; "
                                        "use model = \"flock2\" or remove them");
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    TableReader& r = obstacles[i];
    if (o.shape == ObstacleKind::kMesh) {
      if (o.mesh.empty()) {
        ctx.error(r.whereOf("shape"), r.label("mesh") +
                                          "shape = \"mesh\" needs a mesh file "
                                          "(mesh = \"path/to/file.obj\")");
        continue;
      }
      if (!(o.scale.minCoeff() > 0)) {
        ctx.error(r.whereOf("scale"), r.label("scale") + "every component must be > 0");
      }
      try {
        const TriangleMesh m = loadTriangleMesh(o.mesh);
        if (m.triangleCount() < 4 && o.convex) {
          ctx.error(r.whereOf("mesh"), r.label("mesh") + o.mesh +
                                           ": a convex obstacle needs at "
                                           "least 4 triangles");
        }
      } catch (const MeshError& e) {
        ctx.error(r.whereOf("mesh"), r.label("mesh") + e.what());
      }
    }
    if (o.shape == ObstacleKind::kBox && !(o.size.minCoeff() > 0)) {
      ctx.error(r.whereOf("size"), r.label("size") + "every edge must be > 0 m");
    }
    if (o.shape == ObstacleKind::kCapsule && o.height < 2 * o.radius) {
      ctx.error(r.whereOf("height"), r.label("height") +
                                         "a capsule's height (caps included) must "
                                         "be at least 2 radius (" +
                                         fmt(2 * o.radius) + " m)");
    }
  }
  const WorldSettings& w = s.world;
  for (std::size_t i = 0; i < s.predators.size(); ++i) {
    const PredatorSpawn& p = s.predators[i];
    const double floor_y = w.ground ? w.ground_height : w.min.y();
    if (p.position.y() <= floor_y || p.position.y() >= w.max.y() ||
        (!w.wrap && (p.position.x() < w.min.x() || p.position.x() > w.max.x() ||
                     p.position.z() < w.min.z() || p.position.z() > w.max.z()))) {
      ctx.error(predators[i].whereOf("position"),
                predators[i].label("position") + "must lie inside the world, above the ground");
    }
  }
  if (!s.predators.empty()) {
    if (s.predator_flight.min_speed >= s.predator_flight.max_speed) {
      ctx.error(predator_flight.whereOf("min_speed"),
                predator_flight.label("min_speed") + "must be below max_speed");
    } else {
      try {
        checkAttitudeStep(FlightModel(s.predatorFlightParams()), s.simulation.dt, predator_flight,
                          sim, ctx);
      } catch (const std::invalid_argument& e) {
        ctx.error(predator_flight.whereOf("mass"), std::string("[predator_flight] ") + e.what());
      }
    }
    if (s.hunt.catch_radius >= s.hunt.strike_distance) {
      ctx.error(hunt.whereOf("catch_radius"), hunt.label("catch_radius") +
                                                  "must be smaller than "
                                                  "strike_distance (" +
                                                  fmt(s.hunt.strike_distance) + " m)");
    }
  }
}

}  // namespace

void checkScene(Scene& s, Context& ctx, SceneReaders& r) {
  auto& t = r.tables;
  checkCombinations(s, ctx, t.at("simulation"), t.at("world"), t.at("flight"), t.at("output"),
                    r.arrays["flock"]);
  // The vision delay is a whole number of substeps, not rounded to one.
  const double delay_steps = s.perception_delay / s.simulation.dt;
  if (std::abs(delay_steps - std::round(delay_steps)) > 1e-6) {
    const double lo = std::floor(delay_steps) * s.simulation.dt;
    const double hi = std::ceil(delay_steps) * s.simulation.dt;
    const TableReader& social = t.at("social");
    ctx.error(social.whereOf("perception_delay"),
              social.label("perception_delay") + "must be a whole number of substeps (dt " +
                  fmt(s.simulation.dt) + " s): use " + fmt(lo) + " or " + fmt(hi));
  }
  // The turn commit's unwrapped bearings need the saturating target sum; the wrapped sum
  // would undo them.
  if (s.social.align_turn_commit && !s.social.integrator.saturates()) {
    const TableReader& social = t.at("social");
    ctx.error(social.whereOf("saturating_target"),
              social.label("saturating_target") + "must be true with align_turn_commit = true (" +
                  social.whereOf("align_turn_commit") +
                  "), whose unwrapped bearings the wrapped sum would undo; remove "
                  "saturating_target = false or set align_turn_commit = false");
  }
  // The level lead changes the lead; without one it would do nothing.
  if (s.social.level_lead && !(s.social.align_lead_time > 0)) {
    const TableReader& social = t.at("social");
    ctx.error(social.whereOf("level_lead"),
              social.label("level_lead") + "needs align_lead_time > 0 (" +
                  social.whereOf("align_lead_time") +
                  "), the lead it changes; remove level_lead or set align_lead_time");
  }
  if (s.social.align_turn_commit && s.social.level_lead) {
    const TableReader& social = t.at("social");
    ctx.error(social.whereOf("level_lead"),
              social.label("level_lead") + "cannot be combined with align_turn_commit = true (" +
                  social.whereOf("align_turn_commit") +
                  "), whose unwrapping tracks the term's own bearing; set one of them to false");
  }
  // Checkpoints fall on whole steps, not rounded to one.
  const double checkpoint_steps = s.output.checkpoint_every / s.simulation.dt;
  if (std::abs(checkpoint_steps - std::round(checkpoint_steps)) > 1e-6) {
    const double lo = std::max(1.0, std::floor(checkpoint_steps)) * s.simulation.dt;
    const double hi = std::ceil(checkpoint_steps) * s.simulation.dt;
    const TableReader& output = t.at("output");
    ctx.error(output.whereOf("checkpoint_every"),
              output.label("checkpoint_every") + "must be a whole number of steps (dt " +
                  fmt(s.simulation.dt) + " s): use " + fmt(lo) + " or " + fmt(hi));
  }
  if (!ctx.errors.empty()) return;
  checkWorldObjects(s, ctx, t.at("simulation"), t.at("predator_flight"), t.at("hunt"),
                    r.arrays["obstacle"], r.arrays["predator"]);
}

}  // namespace flock2::schema
