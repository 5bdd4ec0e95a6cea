// The scene schema: every key set to a value other than its default survives the resolved scene
// (reading, writing and reading again), enum names round-trip, and the README holds the
// generated reference.
#include "flock2/scene/scene_schema.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "flock2/scene/scene_loader.hpp"

namespace flock2 {
namespace {

const char* kBase = R"(
[[flock]]
count = 10
)";

// The scene an entry of an array table needs: an obstacle of a shape the key applies to, or a
// predator; or the setting a key applies under (social.trim_time).
std::string baseFor(const KeyInfo& k) {
  std::string text = kBase;
  if (k.table == "predator") text += "\n[[predator]]\n";
  // The trim's time constant applies only in the trimmed bearing frame.
  if (k.table == "social" && k.key == "trim_time")
    text += "\n[social]\nbearing_frame = \"trimmed\"\n";
  if (k.table != "obstacle") return text;
  const std::string mesh = std::string(FLOCK2_SOURCE_DIR) + "/meshes/tower.obj";
  if (k.key == "mesh" || k.key == "convex" || k.key == "scale")
    return text + "\n[[obstacle]]\nshape = \"mesh\"\nmesh = \"" + mesh + "\"\n";
  if (k.key == "radius") return text + "\n[[obstacle]]\nshape = \"sphere\"\n";
  if (k.key == "height") return text + "\n[[obstacle]]\nshape = \"cylinder\"\n";
  return text + "\n[[obstacle]]\n";  // a box
}

// The TOML text of a few values other than the default, in the order to try them.
std::vector<std::string> otherValues(const KeyInfo& k) {
  std::vector<std::string> out;
  auto inRange = [&](double v) {
    return (k.lo_open ? v > k.lo : v >= k.lo) && (k.hi_open ? v < k.hi : v <= k.hi);
  };
  auto number = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    std::string t = s.str();
    if (t.find_first_of(".e") == std::string::npos) t += ".0";
    return t;
  };
  switch (k.kind) {
    case KeyKind::kNumber:
    case KeyKind::kAngle: {
      const double d = std::stod(k.default_value);
      for (const double v : {d * 1.25, d + 0.5, d * 0.8, d - 0.5, 0.5 * (k.lo + k.hi)}) {
        if (std::isfinite(v) && v != d && inRange(v)) out.push_back(number(v));
      }
      break;
    }
    case KeyKind::kInteger: {
      const long long d = std::stoll(k.default_value);
      if (double(d + 1) <= k.hi) out.push_back(std::to_string(d + 1));
      if (double(d - 1) >= k.lo) out.push_back(std::to_string(d - 1));
      break;
    }
    case KeyKind::kBoolean:
      out.push_back(k.default_value == "true" ? "false" : "true");
      break;
    case KeyKind::kChoice:
      for (const std::string& c : k.choices)
        if ("\"" + c + "\"" != k.default_value) out.push_back("\"" + c + "\"");
      break;
    case KeyKind::kPath:
      out.push_back("\"" + std::string(FLOCK2_SOURCE_DIR) + "/meshes/tree.obj\"");
      break;
    case KeyKind::kText:
      out.push_back("\"other\"");
      break;
    case KeyKind::kVec3: {
      double v[3];
      std::sscanf(k.default_value.c_str(), "[%lf, %lf, %lf]", &v[0], &v[1], &v[2]);
      for (const double shift : {-0.5, 0.5}) {
        out.push_back("[" + number(v[0] * 1.25 + shift) + ", " + number(v[1] * 1.25 + shift) +
                      ", " + number(v[2] * 1.25 + shift) + "]");
      }
      break;
    }
  }
  return out;
}

// The non-comment lines of a resolved scene.
std::vector<std::string> keyLines(const std::string& resolved) {
  std::vector<std::string> lines;
  std::istringstream in(resolved);
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') lines.push_back(l);
  return lines;
}

TEST(SceneSchema, EveryKeySetToAnotherValueRoundTripsThroughTheResolvedScene) {
  const std::vector<KeyInfo> keys = sceneKeys();
  ASSERT_GT(keys.size(), 150u);
  std::set<std::string> seen;
  for (const KeyInfo& k : keys) {
    const std::string path = k.table + (k.array ? ".0." : ".") + k.key;
    EXPECT_TRUE(seen.insert(path).second) << path << " is described twice";
    const std::string base = baseFor(k);
    const std::vector<std::string> before = keyLines(resolvedSceneToml(parseScene(base, "t.toml")));
    std::string messages;
    bool tried = false;
    for (const std::string& value : otherValues(k)) {
      Scene s;
      try {
        s = parseScene(base, "t.toml", std::vector<std::string>{path + "=" + value});
      } catch (const SceneError& e) {
        messages += std::string("\n  ") + value + ": " + e.what();
        continue;
      }
      tried = true;
      const std::string resolved = resolvedSceneToml(s);
      const std::vector<std::string> after = keyLines(resolved);
      // Exactly this key's line changed (an obstacle's shape also changes which keys apply),
      // and it reads back to the same scene.
      if (path == "obstacle.0.shape") {
        EXPECT_NE(std::find(after.begin(), after.end(), "shape = " + value), after.end());
      } else {
        ASSERT_EQ(after.size(), before.size()) << path;
        int changed = 0;
        for (std::size_t i = 0; i < after.size(); ++i) {
          if (after[i] == before[i]) continue;
          ++changed;
          EXPECT_EQ(after[i].rfind(k.key + " = ", 0), 0u) << path << ": " << after[i];
        }
        EXPECT_EQ(changed, 1) << path << " = " << value;
      }
      EXPECT_EQ(keyLines(resolvedSceneToml(parseScene(resolved, "resolved.toml"))), after) << path;
      break;
    }
    EXPECT_TRUE(tried) << path << ": no other value loaded" << messages;
  }
}

TEST(SceneSchema, EveryKeyHasAMeaningAndEveryChoiceItsNames) {
  for (const KeyInfo& k : sceneKeys()) {
    EXPECT_GT(k.doc.size(), 8u) << k.table << "." << k.key;
    if (k.kind == KeyKind::kChoice) {
      EXPECT_GE(k.choices.size(), 2u) << k.key;
      EXPECT_NE(std::find(k.choices.begin(), k.choices.end(),
                          k.default_value.substr(1, k.default_value.size() - 2)),
                k.choices.end())
          << k.key << ": the default is one of the choices";
    }
  }
  EXPECT_STREQ(nameOf(SceneModel::kReynolds), "reynolds");
  EXPECT_STREQ(nameOf(RenderColour::kAcceleration), "acceleration");
  EXPECT_STREQ(nameOf(RenderColour::kBank), "bank");
  EXPECT_STREQ(nameOf(TargetRule::kIsolated), "isolated");
}

TEST(SceneSchema, TheReadmeHoldsTheGeneratedReference) {
  std::ifstream in(std::string(FLOCK2_SOURCE_DIR) + "/README.md");
  std::stringstream s;
  s << in.rdbuf();
  const std::string readme = s.str();
  const std::string begin = "<!-- scene-reference:begin -->\n",
                    end = "<!-- scene-reference:end -->";
  const std::size_t a = readme.find(begin), b = readme.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_TRUE(readme.substr(a + begin.size(), b - a - begin.size()) == sceneReferenceMarkdown())
      << "README.md's scene reference is out of date: run tools/update_reference.sh";
}

}  // namespace
}  // namespace flock2
