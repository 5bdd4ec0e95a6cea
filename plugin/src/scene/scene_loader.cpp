#include "flock2/scene/scene_loader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>

#include "flock2/flight/attitude_controller.hpp"
#include "flock2/flight/flight_model.hpp"
#include "flock2/render/image.hpp"
#include "flock2/version.hpp"
#include "flock2/world/triangle_mesh.hpp"

namespace flock2 {

SceneError::SceneError(std::vector<std::string> messages)
    : std::runtime_error([&] {
        std::string all;
        for (const std::string& m : messages) all += (all.empty() ? "" : "\n") + m;
        return all;
      }()),
      messages_(std::move(messages)) {}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Paper symbols users may reach for, mapped to this project's key names (for did-you-mean).
const std::map<std::string, std::string> kAliases = {
    {"k_avoid", "avoid"},
    {"k_align", "align"},
    {"k_cohes", "cohesion"},
    {"k_coh", "cohesion"},
    {"k_cohesion", "cohesion"},
    {"k_bound", "boundary"},
    {"b", "boundary_size"},
    {"n_topo", "neighbors"},
    {"neighbours", "neighbors"},
    {"k_r", "reaction_time"},
    {"reaction_speed", "reaction_time"},
    {"k_s", "dynamic_stability"},
    {"k_power", "thrust"},
    {"power", "thrust"},
    {"v_min", "min_speed"},
    {"v_max", "max_speed"},
    {"c_l", "lift_coefficient"},
    {"c_d", "drag_coefficient"},
    {"rho", "air_density"},
    {"field_of_view", "fov"},
    {"t_start", "settle_time"},
    {"t_sim", "duration"},
    {"num_birds", "count"},
    {"flocks", "flock"},
};

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The closest known key, if it is close enough to be a plausible typo (or a paper alias).
std::string suggestion(const std::string& key, const std::vector<std::string>& known) {
  const auto alias = kAliases.find(lower(key));
  if (alias != kAliases.end() &&
      std::find(known.begin(), known.end(), alias->second) != known.end()) {
    return alias->second;
  }
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(lower(key), k);
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

// The shortest text that reads back to exactly `v` (std::to_chars), as a TOML float.
std::string fmt(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";  // keep it a float
  return s;
}

// Collects messages with their source positions.
struct Context {
  std::string file;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;  // accepted, but probably not what was meant

  std::string where(const toml::source_region& r, const std::string& key_path) const {
    if (r.begin.line == 0) return "--set " + key_path;
    const std::string f = r.path ? *r.path : file;
    return f + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
  }
  void error(const std::string& w, const std::string& what) { errors.push_back(w + ": " + what); }
  void warn(const std::string& w, const std::string& what) { warnings.push_back(w + ": " + what); }
};

// A numeric range with open or closed ends, printable as "[0, 1)".
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    return std::string(lo_open ? "(" : "[") + (std::isinf(lo) ? "-inf" : fmt(lo)) + ", " +
           (std::isinf(hi) ? "inf" : fmt(hi)) + (hi_open ? ")" : "]");
  }
};
Range atLeast(double lo) {
  return {lo, kInf, false, true};
}
Range above(double lo) {
  return {lo, kInf, true, true};
}
Range between(double lo, double hi) {
  return {lo, hi, false, false};
}

const char* typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::string shown(const toml::node& n) {
  std::ostringstream s;
  if (n.is_table()) return "a table";
  n.visit([&s](auto&& v) { s << v; });
  return s.str();
}

// Reads the keys of one table, checks types and ranges, then reports the keys it did not know.
class TableReader {
 public:
  TableReader(const toml::table* table, std::string section, Context& ctx)
      : table_(table), section_(std::move(section)), ctx_(ctx) {}

  void number(const char* key, double& out, Range range, const char* unit) {
    const toml::node* n = take(key);
    if (!n) return;
    const auto v = n->value<double>();
    if (!n->is_number() || !v)
      return wrong(*n, key, std::string("a number in ") + range.text() + unit);
    if (!range.contains(*v)) {
      return ctx_.error(at(*n, key), label(key) + "expected a number in " + range.text() + unit +
                                         ", got " + shown(*n));
    }
    out = *v;
  }
  // An angle in degrees. A value below 2 pi where the default is large is most likely radians
  // typed by mistake (fov = 5.06 for 290 degrees): accepted, with a warning naming the fix.
  void angle(const char* key, double& out, Range range) {
    const double default_deg = out;
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    number(key, out, range, " degrees");
    constexpr double kTwoPi = 6.283185307179586;
    if (n && out != default_deg && out != 0 && std::abs(out) < kTwoPi &&
        std::abs(default_deg) >= 15) {
      ctx_.warn(at(*n, key), label(key) + fmt(out) + " degrees is less than 2 pi; angles are in " +
                                 "degrees here (the default is " + fmt(default_deg) +
                                 "); if you meant " + fmt(out) + " rad, write " +
                                 fmt(std::round(out * 180 / 3.141592653589793 * 10) / 10));
    }
  }
  // Whether `key` was given by --set rather than by the file.
  bool fromOverride(const char* key) const {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    return n && n->source().begin.line == 0;
  }
  void integer(const char* key, std::int64_t& out, std::int64_t lo, std::int64_t hi,
               const char* unit) {
    const toml::node* n = take(key);
    if (!n) return;
    const std::string expected =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + unit;
    if (!n->is_integer()) return wrong(*n, key, expected);
    const std::int64_t v = *n->value<std::int64_t>();
    if (v < lo || v > hi)
      return ctx_.error(at(*n, key),
                        label(key) + "expected " + expected + ", got " + std::to_string(v));
    out = v;
  }
  void boolean(const char* key, bool& out) {
    const toml::node* n = take(key);
    if (!n) return;
    if (!n->is_boolean()) return wrong(*n, key, "true or false");
    out = *n->value<bool>();
  }
  void choice(const char* key, std::string& out, const std::vector<std::string>& choices) {
    const toml::node* n = take(key);
    if (!n) return;
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + ('"' + c + '"');
    if (!n->is_string()) return wrong(*n, key, "one of " + list);
    const std::string v = *n->value<std::string>();
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
      return ctx_.error(at(*n, key),
                        label(key) + "expected one of " + list + ", got \"" + v + "\"");
    }
    out = v;
  }
  void text(const char* key, std::string& out) {
    const toml::node* n = take(key);
    if (!n) return;
    if (!n->is_string()) return wrong(*n, key, "a string");
    out = *n->value<std::string>();
  }
  const toml::node* node(const char* key) const { return table_ ? table_->get(key) : nullptr; }
  void vec3(const char* key, Vec3& out, const char* unit) {
    const toml::node* n = take(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    const std::string expected = std::string("an array of 3 numbers") + unit;
    if (!a || a->size() != 3) return wrong(*n, key, expected);
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      const auto x = a->get(i)->value<double>();
      if (!a->get(i)->is_number() || !x || !std::isfinite(*x)) return wrong(*n, key, expected);
      v[i] = *x;
    }
    out = v;
  }
  // Reports every key of the table that no reader asked for, with a suggestion.
  void finish() {
    if (!table_) return;
    for (auto&& [k, v] : *table_) {
      const std::string key(k.str());
      if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
      std::string msg = label(key.c_str()) + "unknown key";
      const std::string s = suggestion(key, known_);
      if (!s.empty()) msg += "; did you mean \"" + s + "\"?";
      ctx_.error(ctx_.where(k.source(), path(key.c_str())), msg);
    }
  }
  // Where `key` is (or the table, if the key is absent), for combination checks.
  std::string whereOf(const char* key) const {
    if (table_) {
      if (const toml::node* n = table_->get(key)) return at(*n, key);
      if (table_->source().begin.line) return ctx_.where(table_->source(), section_);
    }
    return ctx_.file;
  }
  std::string label(const char* key) const { return "[" + section_ + "] " + key + ": "; }

 private:
  const toml::node* take(const char* key) {
    known_.emplace_back(key);
    return table_ ? table_->get(key) : nullptr;
  }
  // The --set path of a key: "flock 0" + "count" -> "flock.0.count".
  std::string path(const char* key) const {
    std::string p = section_ + "." + key;
    std::replace(p.begin(), p.end(), ' ', '.');
    return p;
  }
  std::string at(const toml::node& n, const char* key) const {
    return ctx_.where(n.source(), path(key));
  }
  void wrong(const toml::node& n, const char* key, const std::string& expected) {
    std::string msg = label(key);
    msg += "expected ";
    msg += expected;
    msg += ", got ";
    msg += typeName(n);
    if (!n.is_table() && !n.is_array()) {
      msg += ' ';
      msg += shown(n);
    }
    ctx_.error(at(n, key), msg);
  }

  const toml::table* table_;
  std::string section_;
  Context& ctx_;
  std::vector<std::string> known_;
};

// --set overrides: "a.b.c=value" into the parsed table.
void applyOverride(toml::table& root, const std::string& text, Context& ctx) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    return ctx.error("--set " + text, "expected key.path=value, e.g. social.boundary=0");
  }
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  toml::node* node = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (toml::table* t = node->as_table()) {
      if (!t->contains(parts[i])) t->insert(parts[i], toml::table{});
      node = t->get(parts[i]);
    } else if (toml::array* a = node->as_array()) {
      char* end = nullptr;
      const long idx = std::strtol(parts[i].c_str(), &end, 10);
      if (*end || idx < 0 || std::size_t(idx) >= a->size()) {
        return ctx.error("--set " + text, "\"" + parts[i] + "\" is not an index of the " +
                                              std::to_string(a->size()) + " entries there");
      }
      node = a->get(std::size_t(idx));
    } else {
      return ctx.error("--set " + text, "\"" + parts[i] + "\" is not a table");
    }
  }
  toml::table* target = node->as_table();
  if (!target) return ctx.error("--set " + text, "the key's parent is not a table");
  // The value in TOML syntax; a bare word is taken as a string (model=flock2).
  toml::table holder;
  try {
    holder = toml::parse("v = " + value);
    target->insert_or_assign(parts.back(), *holder.get("v"));
  } catch (const toml::parse_error&) {
    target->insert_or_assign(parts.back(), value);
  }
}

void readFlight(TableReader& r, FlightParams& f, double& stall_angle_deg) {
  r.number("mass", f.mass, above(0), " kg");
  r.number("wing_area", f.wing_area, above(0), " m^2");
  r.number("wing_span", f.wing_span, above(0), " m");
  Vec3 inertia(f.inertia.roll, f.inertia.yaw, f.inertia.pitch);
  r.vec3("inertia", inertia, " kg m^2 (roll, yaw, pitch)");
  f.inertia = {inertia.x(), inertia.y(), inertia.z()};
  r.number("lift_coefficient", f.lift_coefficient_trim, above(0), "");
  r.number("drag_coefficient", f.drag_coefficient_trim, above(0), "");
  r.angle("stall_angle", stall_angle_deg, {0, 45, true, true});
  r.number("stall_sharpness", f.stall_sharpness, above(0), " per rad");
  r.number("usable_lift_fraction", f.usable_lift_fraction, {0, 1, true, false}, "");
  r.number("thrust", f.thrust, atLeast(0), " N");
  r.number("min_speed", f.min_speed, atLeast(0), " m/s");
  r.number("max_speed", f.max_speed, above(0), " m/s");
  r.number("speed_band_gain", f.speed_band_gain, atLeast(0), " per m/s");
  r.number("cruise_hold_time", f.cruise_hold_time, atLeast(0), " s");
  r.number("cruise_speed", f.cruise_speed, above(0), " m/s");
  r.number("reaction_time", f.reaction_time, above(0), " s");
  r.number("dynamic_stability", f.dynamic_stability, atLeast(0), "");
  r.number("attitude_bandwidth", f.attitude_bandwidth, above(0), "");
  r.number("attitude_damping", f.attitude_damping, above(0), "");
  r.number("level_gain", f.level_gain, atLeast(0), "");
}

void readSocial(TableReader& r, Scene& s) {
  SocialParams& p = s.social;
  r.number("avoid", p.avoid, atLeast(0), "");
  r.number("align", p.align, atLeast(0), "");
  r.number("cohesion", p.cohesion, atLeast(0), "");
  r.number("boundary", p.boundary, atLeast(0), "");
  r.number("boundary_size", p.boundary_size, atLeast(0), " birds");
  r.integer("neighbors", s.neighbours, 0, kMaxNeighbours, " birds");
  r.angle("fov", s.field_of_view_deg, between(0, 360));
  r.number("radius", s.radius, above(0), " m");
  r.number("avoid_floor", p.avoid_floor, above(0), " m");
  r.number("avoid_radius", p.avoid_radius, atLeast(0), " m");
  r.choice("boundary_centroid", s.boundary_centroid, {"flock", "visible", "neighbours"});
  r.choice("boundary_weight", s.boundary_weight, {"count", "centrality"});
  r.choice("bearing_frame", s.bearing_frame, {"body", "motion"});
  r.number("centrality_floor", p.centrality_floor, {0, 1, false, true}, "");
  r.number("ground_band", p.ground_band, atLeast(0), " m");
  r.number("ground_strength", p.ground_strength, atLeast(0), " rad");
  r.number("ceiling_band", p.ceiling_band, atLeast(0), " m");
  r.number("ceiling_strength", p.ceiling_strength, atLeast(0), " rad");
  r.choice("targets", s.targets, {"literal", "integrating"});
  r.number("target_step", p.integrator.target_step, above(0), " s");
  r.number("pitch_decay_time", p.integrator.pitch_decay_time, above(0), " s");
  r.angle("max_heading_error", s.max_heading_error_deg, {0, 180, false, true});
  r.angle("pitch_target_min", s.pitch_target_min_deg, between(-90, 0));
  r.angle("pitch_target_max", s.pitch_target_max_deg, between(0, 90));
}

void readSpawn(TableReader& r, FlockSpawn& f) {
  r.integer("count", f.count, 1, 2'000'000, " birds");
  r.choice("shape", f.shape, {"ball", "box"});
  r.vec3("center", f.center, " m");
  r.number("radius", f.radius, above(0), " m");
  r.vec3("size", f.size, " m");
  r.number("speed", f.speed, above(0), " m/s");
  r.number("heading", f.heading, between(-360, 360), " degrees");
  r.angle("heading_spread", f.heading_spread, between(0, 360));
}

void readObstacle(TableReader& r, ObstacleSpec& o) {
  r.choice("shape", o.shape, {"box", "sphere", "cylinder", "capsule", "mesh"});
  r.text("mesh", o.mesh);
  r.boolean("convex", o.convex);
  r.vec3("size", o.size, " m");
  r.number("radius", o.radius, above(0), " m");
  r.number("height", o.height, above(0), " m");
  r.vec3("position", o.position, " m");
  r.vec3("rotation", o.rotation, " degrees about x, y, z");
  r.vec3("scale", o.scale, " (per axis)");
}

void readPredator(TableReader& r, PredatorSpawn& p) {
  r.vec3("position", p.position, " m");
  r.number("heading", p.heading, between(-360, 360), " degrees");
  r.number("speed", p.speed, above(0), " m/s");
}

void readHunt(TableReader& r, HuntParams& h) {
  std::string target = h.target == TargetRule::kNearest      ? "nearest"
                       : h.target == TargetRule::kPeripheral ? "peripheral"
                                                             : "isolated";
  r.choice("target", target, {"nearest", "peripheral", "isolated"});
  h.target = target == "nearest"      ? TargetRule::kNearest
             : target == "peripheral" ? TargetRule::kPeripheral
                                      : TargetRule::kIsolated;
  r.number("cruise_height", h.cruise_height, between(-1e4, 1e4), " m");
  r.number("cruise_radius", h.cruise_radius, above(0), " m");
  r.number("cruise_time", h.cruise_time, atLeast(0), " s");
  r.number("chase_time", h.chase_time, above(0), " s");
  r.number("strike_distance", h.strike_distance, above(0), " m");
  r.number("strike_time", h.strike_time, above(0), " s");
  r.number("catch_radius", h.catch_radius, above(0), " m");
  r.number("recover_time", h.recover_time, atLeast(0), " s");
  r.number("chase_gain", h.chase_gain, above(0), "");
  r.number("strike_gain", h.strike_gain, above(0), "");
  r.number("lead_time", h.lead_time, atLeast(0), " s");
}

void readRender(TableReader& r, RenderSettings& v, const Context& ctx);

// Mesh paths: relative to the scene file's folder (to the working folder for --set and for
// text without a file), stored absolute.
std::string resolveMeshPath(const std::string& mesh, const toml::node* node, const Context& ctx) {
  std::filesystem::path p(mesh);
  if (p.is_absolute() || mesh.empty()) return mesh;
  const bool from_file = node && node->source().begin.line != 0 && !ctx.file.empty();
  const std::filesystem::path base =
      from_file ? std::filesystem::path(ctx.file).parent_path() : std::filesystem::path();
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(base / p, ec);
  return ec ? mesh : abs.lexically_normal().string();
}

// The attitude servo must be integrable at the substep (attitudeStepCheck): a scene whose
// bandwidth is too high for its dt would only go non-finite some steps into the run.
void checkAttitudeStep(const FlightModel& model, double dt, const TableReader& flight,
                       const TableReader& sim, Context& ctx) {
  const AttitudeStepCheck c = attitudeStepCheck(model, dt);
  if (c.stable()) return;
  char limits[160];
  std::snprintf(limits, sizeof limits, "lower attitude_bandwidth below %.3g or dt below %.3g s",
                c.max_bandwidth, c.max_dt);
  ctx.error(flight.whereOf("attitude_bandwidth"),
            flight.label("attitude_bandwidth") + fmt(model.params().attitude_bandwidth) +
                " at dt " + fmt(dt) + " s (" + sim.whereOf("dt") +
                ") is too fast for the step to integrate: the attitude servo's stiffest mode, " +
                fmt(std::round(c.omega * 10) / 10) + " rad/s at max_speed, times dt is " +
                fmt(std::round(c.omega_dt * 1000) / 1000) + ", above the stable " +
                fmt(std::round(c.limit * 1000) / 1000) + "; " + limits);
}

// Checks that need several keys at once.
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
  if (sm.model == "reynolds" && sm.steering != "torque") {
    ctx.error(sim.whereOf("steering"), sim.label("steering") +
                                           "applies to model = \"flock2\" "
                                           "only; remove it for the Reynolds model");
  }
  if (sm.model == "reynolds" && s.reynolds.min_speed >= s.flight.max_speed) {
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
    const Vec3 half = f.shape == "ball" ? Vec3::Constant(f.radius) : Vec3(0.5 * f.size);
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
    if (f.shape == "box" && (f.size.minCoeff() <= 0)) {
      ctx.error(r.whereOf("size"), r.label("size") + "every edge must be > 0 m");
    }
  }
  if (s.birdCount() > 2'000'000) {
    ctx.error(ctx.file, "more than 2,000,000 birds in all [[flock]] tables");
  }
}

void readRender(TableReader& r, RenderSettings& v, const Context& ctx) {
  r.integer("width", v.width, 16, kMaxImageEdge, " pixels");
  r.integer("height", v.height, 16, kMaxImageEdge, " pixels");
  r.number("fps", v.fps, {0, 1000, true, false}, " frames per simulated second");
  r.integer("samples", v.samples, 0, 16, " per pixel");
  r.choice("look", v.look, {"mesh", "dart"});
  r.choice("colour", v.colour, {"plain", "boundary", "acceleration", "reacting"});
  r.number("acceleration_max", v.acceleration_max, above(0), " rad/s^2");
  r.number("bird_scale", v.bird_scale, {0, 1000, true, false}, "");
  r.text("bird_mesh", v.bird_mesh);
  r.text("predator_mesh", v.predator_mesh);
  r.choice("camera", v.camera, {"fixed", "orbit", "follow"});
  r.vec3("position", v.position, " m");
  r.vec3("target", v.target, " m");
  r.angle("fov", v.fov, {0, 180, true, true});
  r.number("distance", v.distance, above(0), " m");
  r.number("elevation", v.elevation, between(-1e4, 1e4), " m");
  r.number("orbit_period", v.orbit_period, above(0), " s");
  const std::string meshes = FLOCK2_MESH_DIR;
  v.bird_mesh = v.bird_mesh.empty() ? meshes + "/starling.obj"
                                    : resolveMeshPath(v.bird_mesh, r.node("bird_mesh"), ctx);
  v.predator_mesh = v.predator_mesh.empty()
                        ? meshes + "/falcon.obj"
                        : resolveMeshPath(v.predator_mesh, r.node("predator_mesh"), ctx);
}

// Obstacles and predators: shape-specific keys, mesh files, spawns inside the world.
void checkWorldObjects(const Scene& s, Context& ctx, TableReader& sim, TableReader& predator_flight,
                       TableReader& hunt, std::vector<TableReader>& obstacles,
                       std::vector<TableReader>& predators) {
  if (s.simulation.model == "reynolds" && (!s.obstacles.empty() || !s.predators.empty())) {
    ctx.error(sim.whereOf("model"), sim.label("model") +
                                        "obstacles and predators steer by turn "
                                        "demands, which the Reynolds baseline does not use; "
                                        "use model = \"flock2\" or remove them");
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    TableReader& r = obstacles[i];
    if (o.shape == "mesh") {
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
    } else if (!o.mesh.empty()) {
      ctx.error(
          r.whereOf("mesh"),
          r.label("mesh") + "a mesh file needs shape = \"mesh\" (shape is \"" + o.shape + "\")");
    }
    // Keys that do not apply to the shape are mistakes, not silently ignored.
    const std::map<std::string, std::vector<const char*>> unused = {
        {"box", {"radius", "height", "convex", "scale"}},
        {"sphere", {"size", "height", "convex", "scale"}},
        {"cylinder", {"size", "convex", "scale"}},
        {"capsule", {"size", "convex", "scale"}},
        {"mesh", {"size", "radius", "height"}}};
    for (const char* key : unused.at(o.shape)) {
      if (r.node(key)) {
        ctx.error(r.whereOf(key), r.label(key) + "does not apply to shape = \"" + o.shape + "\"");
      }
    }
    if (o.shape == "box" && !(o.size.minCoeff() > 0)) {
      ctx.error(r.whereOf("size"), r.label("size") + "every edge must be > 0 m");
    }
    if (o.shape == "capsule" && o.height < 2 * o.radius) {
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

Scene readScene(toml::table& root, Context& ctx, std::span<const std::string> overrides) {
  for (const std::string& o : overrides) applyOverride(root, o, ctx);
  Scene s;
  s.source = ctx.file;
  s.overrides.assign(overrides.begin(), overrides.end());
  auto section = [&](const char* name) -> const toml::table* {
    const toml::node* n = root.get(name);
    if (n && !n->is_table()) {
      ctx.error(ctx.where(n->source(), name),
                std::string("[") + name + "] must be a table, got " + typeName(*n));
      return nullptr;
    }
    return n ? n->as_table() : nullptr;
  };
  TableReader sim(section("simulation"), "simulation", ctx);
  sim.number("dt", s.simulation.dt, {0, 0.1, true, false}, " s");
  sim.number("duration", s.simulation.duration, above(0), " s");
  sim.number("settle_time", s.simulation.settle_time, atLeast(0), " s");
  std::int64_t seed = std::int64_t(s.simulation.seed);
  sim.integer("seed", seed, 0, std::numeric_limits<std::int64_t>::max(), "");
  s.simulation.seed = std::uint64_t(seed);
  sim.choice("model", s.simulation.model, {"flock2", "reynolds"});
  sim.choice("steering", s.simulation.steering, {"torque", "kinematic"});

  TableReader world(section("world"), "world", ctx);
  world.vec3("min", s.world.min, " m");
  world.vec3("max", s.world.max, " m");
  world.boolean("wrap", s.world.wrap);
  world.number("air_density", s.flight.air_density, above(0), " kg/m^3");
  world.number("gravity", s.flight.gravity, above(0), " m/s^2");
  world.vec3("wind", s.world.wind, " m/s");
  world.boolean("ground", s.world.ground);
  world.number("ground_height", s.world.ground_height, {-1e6, 1e6, false, false}, " m");

  TableReader flight(section("flight"), "flight", ctx);
  readFlight(flight, s.flight, s.stall_angle_deg);
  TableReader social(section("social"), "social", ctx);
  readSocial(social, s);
  TableReader reynolds(section("reynolds"), "reynolds", ctx);
  reynolds.number("avoid", s.reynolds.avoid, atLeast(0), " N");
  reynolds.number("align", s.reynolds.align, atLeast(0), " N s/m");
  reynolds.number("cohesion", s.reynolds.cohesion, atLeast(0), " N/m");
  reynolds.number("min_speed", s.reynolds.min_speed, atLeast(0), " m/s");
  reynolds.number("altitude_accel", s.reynolds.altitude_accel, atLeast(0), " m/s^2");
  TableReader output(section("output"), "output", ctx);
  output.number("series_interval", s.output.series_interval, above(0), " s");
  output.boolean("final_state", s.output.final_state);
  output.boolean("energy", s.output.energy);
  output.boolean("spectrum", s.output.spectrum);
  output.integer("spectrum_window", s.output.spectrum_window, 8, 1 << 16, " samples");
  output.integer("spectrum_hop", s.output.spectrum_hop, 1, 1 << 16, " samples");
  output.number("event_threshold", s.output.event_threshold, above(0), "");
  output.integer("trajectory_every", s.output.trajectory_every, 0, 1'000'000'000, " steps");
  output.boolean("render", s.output.render);
  output.number("cluster_distance", s.output.cluster_distance, above(0), " m");
  output.integer("min_subflock", s.output.min_subflock, 1, 1'000'000'000, " birds");
  output.number("close_distance", s.output.close_distance, above(0), " m");
  output.boolean("observables", s.output.observables);
  output.number("observables_interval", s.output.observables_interval, above(0), " s");

  TableReader render(section("render"), "render", ctx);
  readRender(render, s.render, ctx);
  TableReader avoidance(section("avoidance"), "avoidance", ctx);
  avoidance.number("look_ahead", s.avoidance.look_ahead, above(0), " m");
  avoidance.angle("ray_angle", s.avoidance_ray_angle_deg, {0, 90, false, true});
  avoidance.number("strength", s.avoidance.strength, atLeast(0), "");
  TableReader predator_flight(section("predator_flight"), "predator_flight", ctx);
  readFlight(predator_flight, s.predator_flight, s.predator_stall_angle_deg);
  TableReader hunt(section("hunt"), "hunt", ctx);
  readHunt(hunt, s.hunt);
  TableReader escape(section("escape"), "escape", ctx);
  escape.number("detection_radius", s.escape.detection_radius, above(0), " m");
  escape.angle("fov", s.escape_fov_deg, between(0, 360));
  escape.number("strength", s.escape.strength, atLeast(0), "");

  // Arrays of tables: [[flock]], [[obstacle]], [[predator]].
  auto readArray = [&](const char* name, const char* what, std::vector<TableReader>& readers,
                       auto&& read) {
    const toml::node* n = root.get(name);
    if (!n) return;
    const toml::array* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) {
      ctx.error(ctx.where(n->source(), name), std::string(name) + " must be written [[" + name +
                                                  "]] (an array of tables, one per " + what + ")");
      return;
    }
    for (std::size_t i = 0; i < arr->size(); ++i) {
      readers.emplace_back(arr->get(i)->as_table(), std::string(name) + " " + std::to_string(i),
                           ctx);
      read(readers.back());
    }
  };
  std::vector<TableReader> flocks, obstacles, predators;
  readArray("flock", "group of birds", flocks, [&](TableReader& r) {
    s.flocks.emplace_back();
    readSpawn(r, s.flocks.back());
  });
  readArray("obstacle", "obstacle", obstacles, [&](TableReader& r) {
    s.obstacles.emplace_back();
    readObstacle(r, s.obstacles.back());
    s.obstacles.back().mesh = resolveMeshPath(s.obstacles.back().mesh, r.node("mesh"), ctx);
  });
  readArray("predator", "predator", predators, [&](TableReader& r) {
    s.predators.emplace_back();
    readPredator(r, s.predators.back());
  });
  const std::vector<std::string> tables = {
      "simulation", "world",     "flight",   "social",          "reynolds", "output", "flock",
      "obstacle",   "avoidance", "predator", "predator_flight", "hunt",     "escape", "render"};
  for (auto&& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(tables.begin(), tables.end(), key) != tables.end()) continue;
    std::string msg = "unknown table or key \"" + key + "\"";
    const std::string sg = suggestion(key, tables);
    msg += sg.empty() ? "; expected one of [simulation], [world], [flight], [social], [reynolds], "
                        "[output], [[flock]], [[obstacle]], [avoidance], [[predator]], "
                        "[predator_flight], [hunt], [escape], [render]"
                      : "; did you mean \"" + sg + "\"?";
    ctx.error(ctx.where(k.source(), key), msg);
  }
  for (TableReader* r : {&sim, &world, &flight, &social, &reynolds, &output, &avoidance,
                         &predator_flight, &hunt, &escape, &render}) {
    r->finish();
  }
  for (auto* list : {&flocks, &obstacles, &predators}) {
    for (TableReader& r : *list) r.finish();
  }
  if (ctx.errors.empty()) checkCombinations(s, ctx, sim, world, flight, output, flocks);
  if (ctx.errors.empty())
    checkWorldObjects(s, ctx, sim, predator_flight, hunt, obstacles, predators);
  if (ctx.errors.empty() && s.output.render) {  // the meshes frames need, read now
    for (const char* key : {"bird_mesh", "predator_mesh"}) {
      const bool bird = std::string(key) == "bird_mesh";
      if (!bird && s.predators.empty()) continue;
      try {
        loadTriangleMesh(bird ? s.render.bird_mesh : s.render.predator_mesh);
      } catch (const MeshError& e) {
        ctx.error(render.whereOf(key), render.label(key) + e.what());
      }
    }
  }
  if (!ctx.errors.empty()) throw SceneError(ctx.errors);
  s.warnings = std::move(ctx.warnings);
  return s;
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& name,
                 std::span<const std::string> overrides) {
  Context ctx{name, {}, {}};
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw SceneError(
        {ctx.where(e.source(), "") + ": TOML syntax error: " + std::string(e.description())});
  }
  return readScene(root, ctx, overrides);
}

Scene loadScene(const std::filesystem::path& path, std::span<const std::string> overrides) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw SceneError({name + ": is a folder; expected a scene file (.toml)"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw SceneError(
        {name + ": cannot open the scene file (" +
         std::string(std::filesystem::exists(path, ec) ? "permission denied" : "no such file") +
         ")"});
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseScene(buffer.str(), name, overrides);
}

namespace {

// One flight table ([flight] or [predator_flight]); air density and gravity live in [world].
void writeFlight(std::ostringstream& o, const FlightParams& f, double stall_deg,
                 const char* table) {
  auto num = [&o](const char* key, double v) { o << key << " = " << fmt(v) << "\n"; };
  o << "\n[" << table << "]\n";
  num("mass", f.mass);
  num("wing_area", f.wing_area);
  num("wing_span", f.wing_span);
  o << "inertia = [" << fmt(f.inertia.roll) << ", " << fmt(f.inertia.yaw) << ", "
    << fmt(f.inertia.pitch) << "]\n";
  num("lift_coefficient", f.lift_coefficient_trim);
  num("drag_coefficient", f.drag_coefficient_trim);
  num("stall_angle", stall_deg);
  num("stall_sharpness", f.stall_sharpness);
  num("usable_lift_fraction", f.usable_lift_fraction);
  num("thrust", f.thrust);
  num("min_speed", f.min_speed);
  num("max_speed", f.max_speed);
  num("speed_band_gain", f.speed_band_gain);
  num("cruise_hold_time", f.cruise_hold_time);
  num("cruise_speed", f.cruise_speed);
  num("reaction_time", f.reaction_time);
  num("dynamic_stability", f.dynamic_stability);
  num("attitude_bandwidth", f.attitude_bandwidth);
  num("attitude_damping", f.attitude_damping);
  num("level_gain", f.level_gain);
}

}  // namespace

std::string resolvedSceneToml(const Scene& s) {
  std::ostringstream o;
  auto num = [&o](const char* key, double v) { o << key << " = " << fmt(v) << "\n"; };
  auto integer = [&o](const char* key, std::int64_t v) { o << key << " = " << v << "\n"; };
  auto boolean = [&o](const char* key, bool v) {
    o << key << " = " << (v ? "true" : "false") << "\n";
  };
  auto text = [&o](const char* key, const std::string& v) {  // a TOML basic string, escaped
    o << key << " = \"";
    for (const char c : v) {
      if (c == '"' || c == '\\') {
        o << '\\' << c;
      } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(static_cast<unsigned char>(c)));
        o << buf;
      } else {
        o << c;
      }
    }
    o << "\"\n";
  };
  auto vec = [&o](const char* key, const Vec3& v) {
    o << key << " = [" << fmt(v.x()) << ", " << fmt(v.y()) << ", " << fmt(v.z()) << "]\n";
  };
  o << "# Resolved scene written by flock2 " << kVersion << " (commit " << commitId() << ") from "
    << s.source << "\n";
  for (const std::string& set : s.overrides) {  // one comment line each; a newline cannot end it
    std::string shown = set;
    std::replace(shown.begin(), shown.end(), '\n', ' ');
    std::replace(shown.begin(), shown.end(), '\r', ' ');
    o << "#   --set " << shown << "\n";
  }
  o << "# Every key is present with the value the run used; running this file reproduces it.\n\n";
  o << "[simulation]\n";
  num("dt", s.simulation.dt);
  num("duration", s.simulation.duration);
  num("settle_time", s.simulation.settle_time);
  integer("seed", std::int64_t(s.simulation.seed));
  text("model", s.simulation.model);
  text("steering", s.simulation.steering);
  o << "\n[world]\n";
  vec("min", s.world.min);
  vec("max", s.world.max);
  boolean("wrap", s.world.wrap);
  num("air_density", s.flight.air_density);
  num("gravity", s.flight.gravity);
  vec("wind", s.world.wind);
  boolean("ground", s.world.ground);
  num("ground_height", s.world.ground_height);
  writeFlight(o, s.flight, s.stall_angle_deg, "flight");
  const SocialParams& p = s.social;
  o << "\n[social]\n";
  num("avoid", p.avoid);
  num("align", p.align);
  num("cohesion", p.cohesion);
  num("boundary", p.boundary);
  num("boundary_size", p.boundary_size);
  integer("neighbors", s.neighbours);
  num("fov", s.field_of_view_deg);
  num("radius", s.radius);
  num("avoid_floor", p.avoid_floor);
  num("avoid_radius", p.avoid_radius);
  text("boundary_centroid", s.boundary_centroid);
  text("boundary_weight", s.boundary_weight);
  text("bearing_frame", s.bearing_frame);
  num("centrality_floor", s.social.centrality_floor);
  num("ground_band", p.ground_band);
  num("ground_strength", p.ground_strength);
  num("ceiling_band", p.ceiling_band);
  num("ceiling_strength", p.ceiling_strength);
  text("targets", s.targets);
  num("target_step", p.integrator.target_step);
  num("pitch_decay_time", p.integrator.pitch_decay_time);
  num("max_heading_error", s.max_heading_error_deg);
  num("pitch_target_min", s.pitch_target_min_deg);
  num("pitch_target_max", s.pitch_target_max_deg);
  o << "\n[reynolds]\n";
  num("avoid", s.reynolds.avoid);
  num("align", s.reynolds.align);
  num("cohesion", s.reynolds.cohesion);
  num("min_speed", s.reynolds.min_speed);
  num("altitude_accel", s.reynolds.altitude_accel);
  for (const FlockSpawn& fl : s.flocks) {
    o << "\n[[flock]]\n";
    integer("count", fl.count);
    text("shape", fl.shape);
    vec("center", fl.center);
    num("radius", fl.radius);
    vec("size", fl.size);
    num("speed", fl.speed);
    num("heading", fl.heading);
    num("heading_spread", fl.heading_spread);
  }
  for (const ObstacleSpec& ob : s.obstacles) {
    o << "\n[[obstacle]]\n";
    text("shape", ob.shape);
    if (ob.shape == "mesh") {
      text("mesh", ob.mesh);
      boolean("convex", ob.convex);
      vec("scale", ob.scale);
    } else if (ob.shape == "box") {
      vec("size", ob.size);
    } else {
      num("radius", ob.radius);
      if (ob.shape != "sphere") num("height", ob.height);
    }
    vec("position", ob.position);
    vec("rotation", ob.rotation);
  }
  o << "\n[avoidance]\n";
  num("look_ahead", s.avoidance.look_ahead);
  num("ray_angle", s.avoidance_ray_angle_deg);
  num("strength", s.avoidance.strength);
  for (const PredatorSpawn& pr : s.predators) {
    o << "\n[[predator]]\n";
    vec("position", pr.position);
    num("heading", pr.heading);
    num("speed", pr.speed);
  }
  writeFlight(o, s.predator_flight, s.predator_stall_angle_deg, "predator_flight");
  const HuntParams& h = s.hunt;
  o << "\n[hunt]\n";
  text("target", h.target == TargetRule::kNearest      ? "nearest"
                 : h.target == TargetRule::kPeripheral ? "peripheral"
                                                       : "isolated");
  num("cruise_height", h.cruise_height);
  num("cruise_radius", h.cruise_radius);
  num("cruise_time", h.cruise_time);
  num("chase_time", h.chase_time);
  num("strike_distance", h.strike_distance);
  num("strike_time", h.strike_time);
  num("catch_radius", h.catch_radius);
  num("recover_time", h.recover_time);
  num("chase_gain", h.chase_gain);
  num("strike_gain", h.strike_gain);
  num("lead_time", h.lead_time);
  o << "\n[escape]\n";
  num("detection_radius", s.escape.detection_radius);
  num("fov", s.escape_fov_deg);
  num("strength", s.escape.strength);
  const RenderSettings& rs = s.render;
  o << "\n[render]\n";
  integer("width", rs.width);
  integer("height", rs.height);
  num("fps", rs.fps);
  integer("samples", rs.samples);
  text("look", rs.look);
  text("colour", rs.colour);
  num("acceleration_max", rs.acceleration_max);
  num("bird_scale", rs.bird_scale);
  text("bird_mesh", rs.bird_mesh);
  text("predator_mesh", rs.predator_mesh);
  text("camera", rs.camera);
  vec("position", rs.position);
  vec("target", rs.target);
  num("fov", rs.fov);
  num("distance", rs.distance);
  num("elevation", rs.elevation);
  num("orbit_period", rs.orbit_period);
  o << "\n[output]\n";
  num("series_interval", s.output.series_interval);
  boolean("final_state", s.output.final_state);
  boolean("energy", s.output.energy);
  boolean("spectrum", s.output.spectrum);
  integer("spectrum_window", s.output.spectrum_window);
  integer("spectrum_hop", s.output.spectrum_hop);
  num("event_threshold", s.output.event_threshold);
  integer("trajectory_every", s.output.trajectory_every);
  boolean("render", s.output.render);
  num("cluster_distance", s.output.cluster_distance);
  integer("min_subflock", s.output.min_subflock);
  num("close_distance", s.output.close_distance);
  boolean("observables", s.output.observables);
  num("observables_interval", s.output.observables_interval);
  return o.str();
}

}  // namespace flock2
