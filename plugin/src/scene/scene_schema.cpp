#include "flock2/scene/scene_schema.hpp"

#include <sstream>

#include "scene_keys.hpp"
#include "scene_toml.hpp"

namespace flock2 {

// One name table per enum: the scene file's words for its values.
#define FLOCK2_NAMES(Enum, ...)                                 \
  std::span<const NamedValue<Enum>> names(Enum) {               \
    static constexpr NamedValue<Enum> kNames[] = {__VA_ARGS__}; \
    return kNames;                                              \
  }
FLOCK2_NAMES(SceneModel, {SceneModel::kFlock2, "flock2"}, {SceneModel::kReynolds, "reynolds"})
FLOCK2_NAMES(SceneSteering, {SceneSteering::kTorque, "torque"},
             {SceneSteering::kKinematic, "kinematic"})
FLOCK2_NAMES(SpawnShape, {SpawnShape::kBall, "ball"}, {SpawnShape::kBox, "box"})
FLOCK2_NAMES(ObstacleKind, {ObstacleKind::kBox, "box"}, {ObstacleKind::kSphere, "sphere"},
             {ObstacleKind::kCylinder, "cylinder"}, {ObstacleKind::kCapsule, "capsule"},
             {ObstacleKind::kMesh, "mesh"})
FLOCK2_NAMES(RenderLook, {RenderLook::kMesh, "mesh"}, {RenderLook::kDart, "dart"})
FLOCK2_NAMES(RenderColour, {RenderColour::kPlain, "plain"}, {RenderColour::kBoundary, "boundary"},
             {RenderColour::kAcceleration, "acceleration"}, {RenderColour::kReacting, "reacting"},
             {RenderColour::kBank, "bank"})
FLOCK2_NAMES(CameraMode, {CameraMode::kFixed, "fixed"}, {CameraMode::kOrbit, "orbit"},
             {CameraMode::kFollow, "follow"})
FLOCK2_NAMES(TargetReading, {TargetReading::kLiteral, "literal"},
             {TargetReading::kIntegrating, "integrating"})
FLOCK2_NAMES(BoundaryCentroid, {BoundaryCentroid::kFlock, "flock"},
             {BoundaryCentroid::kVisible, "visible"}, {BoundaryCentroid::kNeighbours, "neighbours"})
FLOCK2_NAMES(AvoidFalloff, {AvoidFalloff::kInverse, "inverse"},
             {AvoidFalloff::kInverseSquare, "inverse_square"})
FLOCK2_NAMES(BoundaryWeight, {BoundaryWeight::kCount, "count"},
             {BoundaryWeight::kCentrality, "centrality"})
FLOCK2_NAMES(BearingFrame, {BearingFrame::kBody, "body"}, {BearingFrame::kMotion, "motion"},
             {BearingFrame::kFlow, "flow"}, {BearingFrame::kTrimmed, "trimmed"},
             {BearingFrame::kHead, "head"})
FLOCK2_NAMES(TargetRule, {TargetRule::kNearest, "nearest"}, {TargetRule::kPeripheral, "peripheral"},
             {TargetRule::kIsolated, "isolated"})
FLOCK2_NAMES(AttitudeServo, {AttitudeServo::kExplicit, "explicit"},
             {AttitudeServo::kImplicit, "implicit"})
FLOCK2_NAMES(TrajectoryFormat, {TrajectoryFormat::kCsv, "csv"}, {TrajectoryFormat::kH5md, "h5md"})
#undef FLOCK2_NAMES

namespace {

using schema::fmt;
using schema::Range;
using schema::tomlString;

// Records each key of one table as a KeyInfo (a key visitor of scene_keys.hpp).
class KeyCollector {
 public:
  KeyCollector(std::vector<KeyInfo>& out, const char* table, bool array)
      : out_(out), table_(table), array_(array) {}
  void number(const char* key, double& v, Range r, const char* unit, const char* doc) {
    add(key, KeyKind::kNumber, unit, fmt(v), doc).setRange(r);
  }
  void angle(const char* key, double& v, Range r, const char* doc) {
    add(key, KeyKind::kAngle, "degrees", fmt(v), doc).setRange(r);
  }
  template <class T>
  void integer(const char* key, T& v, std::int64_t lo, std::int64_t hi, const char* unit,
               const char* doc) {
    Entry e = add(key, KeyKind::kInteger, unit, std::to_string(std::int64_t(v)), doc);
    e.info.lo = double(lo), e.info.hi = double(hi);
    e.info.allowed = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
  void boolean(const char* key, bool& v, const char* doc) {
    add(key, KeyKind::kBoolean, "", v ? "true" : "false", doc).info.allowed = "true, false";
  }
  template <class E>
  void choice(const char* key, E& v, const char* doc) {
    KeyInfo& k = add(key, KeyKind::kChoice, "", tomlString(nameOf(v)), doc).info;
    for (const NamedValue<E>& n : names(E{})) {
      k.choices.emplace_back(n.name);
      k.allowed += (k.allowed.empty() ? "" : ", ") + tomlString(n.name);
    }
  }
  void text(const char* key, std::string& v, const char* doc) {
    add(key, KeyKind::kText, "", tomlString(v), doc);
  }
  void path(const char* key, std::string& v, const char* doc) {
    add(key, KeyKind::kPath, "", v.empty() ? "" : tomlString(v), doc).info.allowed = "a file";
  }
  void vec3(const char* key, Vec3& v, const char* unit, const char* doc) {
    triple(key, v.x(), v.y(), v.z(), unit, doc);
  }
  void triple(const char* key, double& a, double& b, double& c, const char* unit, const char* doc) {
    add(key, KeyKind::kVec3, unit, "[" + fmt(a) + ", " + fmt(b) + ", " + fmt(c) + "]", doc)
        .info.allowed = "3 numbers";
  }
  void appliesWhen(bool, const char*, const char*) {}

 private:
  struct Entry {
    KeyInfo& info;
    Entry& setRange(const Range& r) {
      info.lo = r.lo, info.hi = r.hi, info.lo_open = r.lo_open, info.hi_open = r.hi_open;
      info.allowed = schema::rangeText(r);
      return *this;
    }
  };
  Entry add(const char* key, KeyKind kind, const char* unit, std::string def, const char* doc) {
    KeyInfo k;
    k.table = table_, k.array = array_, k.key = key, k.kind = kind;
    k.unit = unit, k.default_value = std::move(def), k.doc = doc;
    out_.push_back(std::move(k));
    return {out_.back()};
  }
  std::vector<KeyInfo>& out_;
  const char* table_;
  bool array_;
};

// Every table of a default scene; arrays of tables described by one default entry.
class SchemaCollector {
 public:
  struct Table {
    std::string name, intro;
    bool array = false;
    std::size_t first = 0, end = 0;  // its keys in `keys`
  };
  template <class Fn>
  void table(const char* name, const char* intro, Fn&& fn) {
    tables.push_back({name, intro, false, keys.size(), 0});
    KeyCollector c(keys, name, false);
    fn(c);
    tables.back().end = keys.size();
  }
  template <class T, class Fn>
  void array(const char* name, const char* intro, std::vector<T>&, Fn&& fn) {
    tables.push_back({name, intro, true, keys.size(), 0});
    KeyCollector c(keys, name, true);
    T entry{};
    fn(c, entry);
    tables.back().end = keys.size();
  }
  std::vector<Table> tables;
  std::vector<KeyInfo> keys;
};

SchemaCollector collect() {
  SchemaCollector c;
  Scene defaults;
  schema::visitScene(c, defaults);
  return c;
}

// A Markdown table cell: the pipe escaped.
std::string cell(const std::string& s) {
  std::string o;
  for (const char ch : s) o += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return o;
}

}  // namespace

std::vector<KeyInfo> sceneKeys() {
  return collect().keys;
}

std::string sceneReferenceMarkdown() {
  const SchemaCollector c = collect();
  std::ostringstream o;
  o << "<!-- Generated by `flock2 reference` from plugin/src/scene/scene_keys.hpp; edit it there"
       " (a test checks that this section is current). -->\n\n"
       "Units are SI with angles in degrees. \"App. A\" is the paper's Appendix A table; \"ours\""
       " marks values the paper does not give. Meshes default to this project's `meshes/`.\n";
  for (const SchemaCollector::Table& t : c.tables) {
    o << "\n**" << (t.array ? "[[" : "[") << t.name << (t.array ? "]]" : "]") << "** " << t.intro
      << "\n\n| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
    for (std::size_t i = t.first; i < t.end; ++i) {
      const KeyInfo& k = c.keys[i];
      const std::string def = k.default_value.empty() ? "–" : "`" + k.default_value + "`";
      o << "| `" << k.key << "` | " << (k.unit.empty() ? "–" : cell(k.unit)) << " | " << cell(def)
        << " | " << (k.allowed.empty() ? "–" : cell(k.allowed)) << " | " << cell(k.doc) << " |\n";
    }
  }
  return o.str();
}

}  // namespace flock2
