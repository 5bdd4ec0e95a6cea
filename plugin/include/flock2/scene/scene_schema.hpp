#pragma once
// The scene file's schema: every table and key once, with its unit, range, default and meaning.
// One description (src/scene/scene_keys.hpp) drives reading a scene, writing the resolved scene
// and the README's scene reference; this header is what other code may ask of it.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "flock2/scene/scene.hpp"

namespace flock2 {

/// An enum value and the name the scene file writes for it.
template <class E>
struct NamedValue {
  E value;
  const char* name;
};

/// The names of each scene enum, in the order the reference lists them (tag-dispatched on a
/// value of the enum: names(SceneModel{})).
std::span<const NamedValue<SceneModel>> names(SceneModel);
std::span<const NamedValue<SceneSteering>> names(SceneSteering);
std::span<const NamedValue<SpawnShape>> names(SpawnShape);
std::span<const NamedValue<ObstacleKind>> names(ObstacleKind);
std::span<const NamedValue<RenderLook>> names(RenderLook);
std::span<const NamedValue<RenderColour>> names(RenderColour);
std::span<const NamedValue<CameraMode>> names(CameraMode);
std::span<const NamedValue<TargetReading>> names(TargetReading);
std::span<const NamedValue<BoundaryCentroid>> names(BoundaryCentroid);
std::span<const NamedValue<AvoidFalloff>> names(AvoidFalloff);
std::span<const NamedValue<BoundaryWeight>> names(BoundaryWeight);
std::span<const NamedValue<BearingFrame>> names(BearingFrame);
std::span<const NamedValue<TargetRule>> names(TargetRule);
std::span<const NamedValue<AttitudeServo>> names(AttitudeServo);
std::span<const NamedValue<TrajectoryFormat>> names(TrajectoryFormat);

/// The scene file's name of an enum value ("flock2" for SceneModel::kFlock2).
template <class E>
const char* nameOf(E value) {
  for (const NamedValue<E>& n : names(E{}))
    if (n.value == value) return n.name;
  return "?";
}

/// What kind of value a key holds.
enum class KeyKind {
  kNumber,   ///< a float (integers accepted)
  kAngle,    ///< a float in degrees
  kInteger,  ///< an integer
  kBoolean,  ///< true or false
  kChoice,   ///< one of a list of names
  kText,     ///< a string
  kPath,     ///< a file path, taken relative to the scene file's folder
  kVec3,     ///< an array of 3 numbers
};

/// One key of the schema, as the reference and tests see it.
struct KeyInfo {
  std::string table;   ///< "simulation", or for an array of tables "flock" ([[flock]])
  bool array = false;  ///< the table is an array of tables
  std::string key;
  KeyKind kind = KeyKind::kNumber;
  std::string unit;       ///< "m", "degrees", "" when none
  double lo = 0, hi = 0;  ///< range of numbers, angles and integers
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;  ///< kChoice: the names
  std::string default_value;         ///< as TOML text (of a default-constructed entry for arrays)
  std::string allowed;               ///< the range or choices as the messages print them
  std::string doc;                   ///< what it means, with its source (App. A, section, ours)
};

/// Every key of every table, in file order.
std::vector<KeyInfo> sceneKeys();

/// The README's scene reference (Markdown): for every table its purpose, then one row per key
/// with unit, default, allowed values and meaning. `flock2 reference` prints it; a test checks
/// the README holds it.
std::string sceneReferenceMarkdown();

}  // namespace flock2
