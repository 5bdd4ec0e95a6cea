// The resolved scene: the schema walked over a Scene, every key written with the value the run
// used (doubles to round-trip exactly).
#include <algorithm>
#include <sstream>

#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_schema.hpp"
#include "flock2/version.hpp"
#include "scene_keys.hpp"
#include "scene_toml.hpp"

namespace flock2 {
namespace {

using schema::fmt;
using schema::Range;
using schema::tomlString;

// Writes one table's keys as `key = value` lines (a key visitor of scene_keys.hpp).
class KeyWriter {
 public:
  explicit KeyWriter(std::ostringstream& o) : o_(o) {}
  void number(const char* key, double& v, Range, const char*, const char*) { line(key, fmt(v)); }
  void angle(const char* key, double& v, Range, const char*) { line(key, fmt(v)); }
  template <class T>
  void integer(const char* key, T& v, std::int64_t, std::int64_t, const char*, const char*) {
    line(key, std::to_string(std::int64_t(v)));
  }
  void boolean(const char* key, bool& v, const char*) { line(key, v ? "true" : "false"); }
  template <class E>
  void choice(const char* key, E& v, const char*) {
    line(key, tomlString(nameOf(v)));
  }
  void text(const char* key, std::string& v, const char*) { line(key, tomlString(v)); }
  void path(const char* key, std::string& v, const char*) { line(key, tomlString(v)); }
  void vec3(const char* key, Vec3& v, const char* unit, const char* doc) {
    triple(key, v.x(), v.y(), v.z(), unit, doc);
  }
  void triple(const char* key, double& a, double& b, double& c, const char*, const char*) {
    std::string v = "[";  // appended piece by piece (GCC 12 warns falsely on a + chain here)
    v += fmt(a);
    v += ", ";
    v += fmt(b);
    v += ", ";
    v += fmt(c);
    v += "]";
    line(key, v);
  }
  void appliesWhen(bool applies, const char*, const char*) { applies_ = applies; }

 private:
  void line(const char* key, const std::string& value) {
    if (applies_) o_ << key << " = " << value << "\n";
  }
  std::ostringstream& o_;
  bool applies_ = true;
};

// Writes every table in schema order; arrays of tables once per entry.
class SceneWriter {
 public:
  explicit SceneWriter(std::ostringstream& o) : o_(o) {}
  template <class Fn>
  void table(const char* name, const char*, Fn&& keys) {
    o_ << "\n[" << name << "]\n";
    KeyWriter w(o_);
    keys(w);
  }
  template <class T, class Fn>
  void array(const char* name, const char*, std::vector<T>& entries, Fn&& keys) {
    for (T& entry : entries) {
      o_ << "\n[[" << name << "]]\n";
      KeyWriter w(o_);
      keys(w, entry);
    }
  }

 private:
  std::ostringstream& o_;
};

}  // namespace

std::string resolvedSceneToml(const Scene& scene) {
  std::ostringstream o;
  o << "# Resolved scene written by flock2 " << kVersion << " (commit " << commitId() << ") from "
    << scene.source << "\n";
  for (const std::string& set : scene.overrides) {  // one comment line each; no newline ends it
    std::string shown = set;
    std::replace(shown.begin(), shown.end(), '\n', ' ');
    std::replace(shown.begin(), shown.end(), '\r', ' ');
    o << "#   --set " << shown << "\n";
  }
  o << "# Every key is present with the value the run used; running this file reproduces it.\n";
  Scene copy = scene;  // the visitors take references; the writer only reads them
  SceneWriter writer(o);
  schema::visitScene(writer, copy);
  return o.str();
}

}  // namespace flock2
