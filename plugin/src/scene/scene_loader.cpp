#include "flock2/scene/scene_loader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

#include "flock2/world/triangle_mesh.hpp"
#include "scene_checks.hpp"
#include "scene_keys.hpp"
#include "scene_toml.hpp"

namespace flock2 {

SceneError::SceneError(std::vector<std::string> messages)
    : std::runtime_error([&] {
        std::string all;
        for (const std::string& m : messages) all += (all.empty() ? "" : "\n") + m;
        return all;
      }()),
      messages_(std::move(messages)) {}

namespace {

using schema::Context;
using schema::TableReader;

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

// Walks the schema over the parsed file: one TableReader per table (kept for the checks), the
// arrays of tables entry by entry, and every top-level name that is not a table of the schema.
class SceneReader {
 public:
  SceneReader(const toml::table& root, Context& ctx) : root_(root), ctx_(ctx) {}

  template <class Fn>
  void table(const char* name, const char*, Fn&& keys) {
    known_.emplace_back(name);
    listed_ += std::string(listed_.empty() ? "" : ", ") + "[" + name + "]";
    const toml::node* n = root_.get(name);
    if (n && !n->is_table()) {
      ctx_.error(ctx_.where(n->source(), name),
                 std::string("[") + name + "] must be a table, got " + schema::typeName(*n));
      n = nullptr;
    }
    TableReader& r =
        readers_.tables.try_emplace(name, n ? n->as_table() : nullptr, name, ctx_).first->second;
    keys(r);
  }

  template <class T, class Fn>
  void array(const char* name, const char*, std::vector<T>& entries, Fn&& keys) {
    known_.emplace_back(name);
    listed_ += std::string(listed_.empty() ? "" : ", ") + "[[" + name + "]]";
    std::vector<TableReader>& readers = readers_.arrays[name];
    const toml::node* n = root_.get(name);
    if (!n) return;
    const toml::array* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) {
      ctx_.error(ctx_.where(n->source(), name),
                 std::string(name) + " must be written [[" + name + "]] (an array of tables)");
      return;
    }
    readers.reserve(arr->size());
    for (std::size_t i = 0; i < arr->size(); ++i) {
      readers.emplace_back(arr->get(i)->as_table(), std::string(name) + " " + std::to_string(i),
                           ctx_);
      entries.emplace_back();
      keys(readers.back(), entries.back());
    }
  }

  // Every top-level name the schema does not know, then every unknown key of every table.
  void finish() {
    for (auto&& [k, v] : root_) {
      const std::string key(k.str());
      if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
      std::string msg = "unknown table or key \"" + key + "\"";
      const std::string sg = schema::suggestion(key, known_);
      msg += sg.empty() ? "; expected one of " + listed_ : "; did you mean \"" + sg + "\"?";
      ctx_.error(ctx_.where(k.source(), key), msg);
    }
    for (auto& [name, r] : readers_.tables) r.finish();
    for (auto& [name, list] : readers_.arrays)
      for (TableReader& r : list) r.finish();
  }

  schema::SceneReaders& readers() { return readers_; }

 private:
  const toml::table& root_;
  Context& ctx_;
  schema::SceneReaders readers_;
  std::vector<std::string> known_;  // table names, in file order
  std::string listed_;              // "[simulation], [world], ..., [[flock]], ..."
};

Scene readScene(toml::table& root, Context& ctx, std::span<const std::string> overrides) {
  for (const std::string& o : overrides) applyOverride(root, o, ctx);
  Scene s;
  s.source = ctx.file;
  s.overrides.assign(overrides.begin(), overrides.end());
  SceneReader reader(root, ctx);
  schema::visitScene(reader, s);
  reader.finish();
  // The default bird and predator meshes are this project's.
  RenderSettings& rs = s.render;
  const std::string meshes = FLOCK2_MESH_DIR;
  if (rs.bird_mesh.empty()) rs.bird_mesh = meshes + "/starling.obj";
  if (rs.predator_mesh.empty()) rs.predator_mesh = meshes + "/falcon.obj";
  if (ctx.errors.empty()) schema::checkScene(s, ctx, reader.readers());
  if (ctx.errors.empty() && s.output.render) {  // the meshes frames need, read now
    TableReader& render = reader.readers().tables.at("render");
    for (const char* key : {"bird_mesh", "predator_mesh"}) {
      const bool bird = std::string(key) == "bird_mesh";
      if (!bird && s.predators.empty()) continue;
      try {
        loadTriangleMesh(bird ? rs.bird_mesh : rs.predator_mesh);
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

}  // namespace flock2
