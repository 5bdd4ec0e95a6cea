#include "scene_toml.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <system_error>

namespace flock2::schema {
namespace {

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

std::string shown(const toml::node& n) {
  std::ostringstream s;
  if (n.is_table()) return "a table";
  n.visit([&s](auto&& v) { s << v; });
  return s.str();
}

std::string withUnit(const char* unit) {
  return unit && *unit ? std::string(" ") + unit : std::string();
}

}  // namespace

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

std::string fmt(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";  // keep it a float
  return s;
}

std::string tomlString(const std::string& v) {
  std::string o = "\"";
  for (const char c : v) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(static_cast<unsigned char>(c)));
      o += buf;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string rangeText(const Range& r) {
  return std::string(r.lo_open ? "(" : "[") + (std::isinf(r.lo) ? "-inf" : fmt(r.lo)) + ", " +
         (std::isinf(r.hi) ? "inf" : fmt(r.hi)) + (r.hi_open ? ")" : "]");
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

std::string Context::where(const toml::source_region& r, const std::string& key_path) const {
  if (r.begin.line == 0) return "--set " + key_path;
  const std::string f = r.path ? *r.path : file;
  return f + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

void TableReader::number(const char* key, double& out, Range range, const char* unit, const char*) {
  const toml::node* n = take(key);
  if (!n) return;
  const auto v = n->value<double>();
  if (!n->is_number() || !v)
    return wrong(*n, key, "a number in " + rangeText(range) + withUnit(unit));
  if (!range.contains(*v)) {
    return ctx_->error(at(*n, key), label(key) + "expected a number in " + rangeText(range) +
                                        withUnit(unit) + ", got " + shown(*n));
  }
  out = *v;
}

void TableReader::angle(const char* key, double& out, Range range, const char* doc) {
  const double default_deg = out;
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  number(key, out, range, "degrees", doc);
  constexpr double kTwoPi = 2 * kPi;
  // Only when the value read as radians would be allowed too: else it cannot have meant them.
  if (n && out != default_deg && out != 0 && std::abs(out) < kTwoPi &&
      std::abs(default_deg) >= 15 && range.contains(degrees(out))) {
    ctx_->warn(at(*n, key), label(key) + fmt(out) + " degrees is less than 2 pi; angles are in " +
                                "degrees here (the default is " + fmt(default_deg) +
                                "); if you meant " + fmt(out) + " rad, write " +
                                fmt(std::round(degrees(out) * 10) / 10));
  }
}

bool TableReader::fromOverride(const char* key) const {
  const toml::node* n = node(key);
  return n && n->source().begin.line == 0;
}

void TableReader::integer(const char* key, std::int64_t& out, std::int64_t lo, std::int64_t hi,
                          const char* unit, const char*) {
  const toml::node* n = take(key);
  if (!n) return;
  const std::string expected =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + withUnit(unit);
  if (!n->is_integer()) return wrong(*n, key, expected);
  const std::int64_t v = *n->value<std::int64_t>();
  if (v < lo || v > hi)
    return ctx_->error(at(*n, key),
                       label(key) + "expected " + expected + ", got " + std::to_string(v));
  out = v;
}

void TableReader::integer(const char* key, std::uint64_t& out, std::int64_t lo, std::int64_t hi,
                          const char* unit, const char* doc) {
  std::int64_t v = std::int64_t(out);
  integer(key, v, lo, hi, unit, doc);
  out = std::uint64_t(v);
}

void TableReader::boolean(const char* key, bool& out, const char*) {
  const toml::node* n = take(key);
  if (!n) return;
  if (!n->is_boolean()) return wrong(*n, key, "true or false");
  out = *n->value<bool>();
}

int TableReader::choiceIndex(const char* key, const std::vector<std::string>& choices) {
  const toml::node* n = take(key);
  if (!n) return -1;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + ('"' + c + '"');
  if (!n->is_string()) {
    wrong(*n, key, "one of " + list);
    return -1;
  }
  const std::string v = *n->value<std::string>();
  const auto it = std::find(choices.begin(), choices.end(), v);
  if (it == choices.end()) {
    ctx_->error(at(*n, key), label(key) + "expected one of " + list + ", got \"" + v + "\"");
    return -1;
  }
  return int(it - choices.begin());
}

void TableReader::text(const char* key, std::string& out, const char*) {
  const toml::node* n = take(key);
  if (!n) return;
  if (!n->is_string()) return wrong(*n, key, "a string");
  out = *n->value<std::string>();
}

void TableReader::path(const char* key, std::string& out, const char* doc) {
  text(key, out, doc);
  const std::filesystem::path p(out);
  if (p.is_absolute() || out.empty()) return;
  const toml::node* n = node(key);
  const bool from_file = n && n->source().begin.line != 0 && !ctx_->file.empty();
  const std::filesystem::path base =
      from_file ? std::filesystem::path(ctx_->file).parent_path() : std::filesystem::path();
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(base / p, ec);
  if (!ec) out = abs.lexically_normal().string();
}

void TableReader::vec3(const char* key, Vec3& out, const char* unit, const char* doc) {
  triple(key, out.x(), out.y(), out.z(), unit, doc);
}

void TableReader::triple(const char* key, double& a, double& b, double& c, const char* unit,
                         const char*) {
  const toml::node* n = take(key);
  if (!n) return;
  const toml::array* arr = n->as_array();
  const std::string expected = "an array of 3 numbers" + withUnit(unit);
  if (!arr || arr->size() != 3) return wrong(*n, key, expected);
  double v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const auto x = arr->get(i)->value<double>();
    if (!arr->get(i)->is_number() || !x || !std::isfinite(*x)) return wrong(*n, key, expected);
    v[i] = *x;
  }
  a = v[0], b = v[1], c = v[2];
}

void TableReader::appliesWhen(bool applies, const char* only_for, const char* current) {
  applies_ = applies;
  only_for_ = only_for;
  current_ = current;
}

void TableReader::finish() {
  if (!table_) return;
  for (auto&& [k, v] : *table_) {
    const std::string key(k.str());
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string msg = label(key.c_str()) + "unknown key";
    const std::string s = suggestion(key, known_);
    if (!s.empty()) msg += "; did you mean \"" + s + "\"?";
    ctx_->error(ctx_->where(k.source(), setPath(key.c_str())), msg);
  }
}

std::string TableReader::whereOf(const char* key) const {
  if (table_) {
    if (const toml::node* n = table_->get(key)) return at(*n, key);
    if (table_->source().begin.line) return ctx_->where(table_->source(), section_);
  }
  return ctx_->file;
}

const toml::node* TableReader::take(const char* key) {
  known_.emplace_back(key);
  const toml::node* n = node(key);
  if (n && !applies_) {
    ctx_->error(at(*n, key),
                label(key) + "does not apply to " + current_ + " (only to " + only_for_ + ")");
    return nullptr;
  }
  return n;
}

// The --set path of a key: "flock 0" + "count" -> "flock.0.count".
std::string TableReader::setPath(const char* key) const {
  std::string p = section_ + "." + key;
  std::replace(p.begin(), p.end(), ' ', '.');
  return p;
}

std::string TableReader::at(const toml::node& n, const char* key) const {
  return ctx_->where(n.source(), setPath(key));
}

void TableReader::wrong(const toml::node& n, const char* key, const std::string& expected) {
  std::string msg = label(key) + "expected " + expected + ", got " + typeName(n);
  if (!n.is_table() && !n.is_array()) msg += " " + shown(n);
  ctx_->error(at(n, key), msg);
}

}  // namespace flock2::schema
