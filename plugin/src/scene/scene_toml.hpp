#pragma once
// Reading one TOML table of a scene with located messages, and the text helpers the reader and
// the writer share. TableReader is the schema's key visitor for reading (scene_keys.hpp).

#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "flock2/scene/scene_schema.hpp"
#include "scene_keys.hpp"

namespace flock2::schema {

/// The shortest text that reads back to exactly `v` (std::to_chars), as a TOML float.
std::string fmt(double v);
/// `v` as a TOML basic string, quoted and escaped.
std::string tomlString(const std::string& v);
/// "[0.0, 1.0)" for messages and the reference.
std::string rangeText(const Range& r);
/// The closest of `known` to `key`, if close enough to be a plausible typo (or a paper alias
/// such as k_bound), else "".
std::string suggestion(const std::string& key, const std::vector<std::string>& known);
/// "a string", "an integer", ... for messages.
const char* typeName(const toml::node& n);

/// Collects messages with their source positions.
struct Context {
  std::string file;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;  ///< accepted, but probably not what was meant

  /// "file:line:column", or "--set key.path" for a node made by an override.
  std::string where(const toml::source_region& r, const std::string& key_path) const;
  void error(const std::string& w, const std::string& what) { errors.push_back(w + ": " + what); }
  void warn(const std::string& w, const std::string& what) { warnings.push_back(w + ": " + what); }
};

/// Reads the keys of one table, checks types and ranges, and at finish() reports the keys it
/// was not asked for, with a suggestion. Out-parameters keep their value (the default) when the
/// key is absent or wrong.
class TableReader {
 public:
  TableReader(const toml::table* table, std::string section, Context& ctx)
      : table_(table), section_(std::move(section)), ctx_(&ctx) {}

  void number(const char* key, double& out, Range range, const char* unit, const char* doc);
  /// An angle in degrees; a value below 2 pi where the default is large is most likely radians
  /// typed by mistake (fov = 5.06 for 290 degrees): accepted, with a warning naming the fix.
  void angle(const char* key, double& out, Range range, const char* doc);
  void integer(const char* key, std::int64_t& out, std::int64_t lo, std::int64_t hi,
               const char* unit, const char* doc);
  void integer(const char* key, std::uint64_t& out, std::int64_t lo, std::int64_t hi,
               const char* unit, const char* doc);
  void boolean(const char* key, bool& out, const char* doc);
  template <class E>
  void choice(const char* key, E& out, const char*) {
    std::vector<std::string> list;
    for (const NamedValue<E>& n : names(E{})) list.emplace_back(n.name);
    const int i = choiceIndex(key, list);
    if (i >= 0) out = names(E{})[std::size_t(i)].value;
  }
  void text(const char* key, std::string& out, const char* doc);
  /// A file path: relative paths are taken from the scene file's folder (from the working
  /// folder for --set and for text without a file) and stored absolute.
  void path(const char* key, std::string& out, const char* doc);
  void vec3(const char* key, Vec3& out, const char* unit, const char* doc);
  void triple(const char* key, double& a, double& b, double& c, const char* unit, const char* doc);
  /// The keys after this apply only when `applies`; one present otherwise is an error naming
  /// `only_for` and the `current` value of what decides it.
  void appliesWhen(bool applies, const char* only_for, const char* current = "");

  /// Reports every key of the table that no reader asked for, with a suggestion.
  void finish();
  /// Whether `key` was given by --set rather than by the file.
  bool fromOverride(const char* key) const;
  const toml::node* node(const char* key) const { return table_ ? table_->get(key) : nullptr; }
  /// Where `key` is (or the table, if the key is absent), for combination checks.
  std::string whereOf(const char* key) const;
  /// "[section] key: ", the start of every message about the key.
  std::string label(const char* key) const { return "[" + section_ + "] " + key + ": "; }

 private:
  const toml::node* take(const char* key);
  int choiceIndex(const char* key, const std::vector<std::string>& choices);
  std::string setPath(const char* key) const;
  std::string at(const toml::node& n, const char* key) const;
  void wrong(const toml::node& n, const char* key, const std::string& expected);

  const toml::table* table_;
  std::string section_;
  Context* ctx_;
  std::vector<std::string> known_;
  bool applies_ = true;
  std::string only_for_, current_;
};

}  // namespace flock2::schema
