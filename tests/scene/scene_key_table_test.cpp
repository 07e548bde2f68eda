// The key table (scene_key_table.h) is the one statement of each key's type, bounds, default and
// requiredness: the keys are those the parser reads, the phrases of its messages state its
// bounds, and scenes/scene.schema.json and the key tables of scenes/README.md say the same. Each
// comparison returns its problems, so that a test can also show that a changed key is caught.
#include <gtest/gtest.h>
#include <ndrender/core/number_text.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/scene/overlay.h>
#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_key_table.h>
#include <ndrender/scene/scene_keys.h>
#include <ndrender/scene/shape_type.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "scene/stated_bounds.h"

namespace ndr {
namespace {

using nlohmann::json;
using Problems = std::vector<std::string>;

std::string source_text(const std::string& relative) {
  std::ifstream in(std::filesystem::path(NDRENDER_SOURCE_DIR) / relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string label(const SceneKey& key) {
  return std::string(key.section) + " " + std::string(key.name);
}

std::string lines_of(const Problems& problems) {
  std::string s;
  for (const std::string& p : problems) s += "\n  " + p;
  return s;
}

// The sections of scene_keys() a key's section stands for: itself, or for "shape" and "overlay
// item" each shape type or overlay item that has the key.
std::vector<std::string> sections_of(const SceneKey& key) {
  const std::string section(key.section);
  if (section != "shape" && section != "overlay item") return {section};
  static const std::set<std::string> kItems = {"overlay title", "overlay counter", "overlay axes",
                                               "overlay legend", "overlay color bar"};
  std::vector<std::string> out;
  for (const auto& [name, keys] : scene_keys()) {
    const bool member = section == "shape" ? name.rfind("shape ", 0) == 0 : kItems.count(name) > 0;
    if (member && std::find(keys.begin(), keys.end(), key.name) != keys.end()) out.push_back(name);
  }
  return out;
}

// ---- bounds -------------------------------------------------------------------------------------

std::string bound_text(const std::optional<SceneKeyBound>& b) {
  if (!b) return "none";
  return number_text(b->value, 17) + (b->exclusive ? " (exclusive)" : "");
}

bool same_bound(const std::optional<SceneKeyBound>& a, const std::optional<SceneKeyBound>& b) {
  if (!a || !b) return !a && !b;
  return a->value == b->value && a->exclusive == b->exclusive;
}

// What `where` states against the key's bounds. `all`: it must state every bound but a guard.
void compare_bounds(const SceneKey& key, const std::optional<SceneKeyBound>& low,
                    const std::optional<SceneKeyBound>& high, bool all, const std::string& where,
                    Problems& problems) {
  const auto one = [&](const char* side, const std::optional<SceneKeyBound>& table,
                       const std::optional<SceneKeyBound>& stated) {
    if (stated ? !same_bound(table, stated) : (all && table && !table->guard))
      problems.push_back(label(key) + ": " + where + " states the " + side + " bound " +
                         bound_text(stated) + "; the table has " + bound_text(table));
  };
  one("low", key.low, low);
  one("high", key.high, high);
}

void compare_prose(const SceneKey& key, const std::string& prose, bool all,
                   const std::string& where, Problems& problems) {
  const test::StatedBounds stated = test::stated_bounds(prose);
  for (const std::string& p : stated.problems) problems.push_back(label(key) + ": " + p);
  compare_bounds(key, stated.low, stated.high, all, where + " \"" + prose + "\"", problems);
}

// The parser's and the builder's phrases state the key's bounds (the builder's every bound but a
// guard) and name its names.
Problems phrase_problems(const SceneKey& key) {
  Problems problems;
  if (key.type == SceneKeyType::kNumber || key.type == SceneKeyType::kInteger) {
    compare_prose(key, std::string(key.type_expected), false, "the type phrase", problems);
    compare_prose(key, std::string(key.range_expected), true, "the range phrase", problems);
    if (key.multiple_of > 0 &&
        std::string(key.range_expected).find("multiple of " + number_text(key.multiple_of)) ==
            std::string::npos)
      problems.push_back(label(key) + ": the range phrase does not say the multiple");
  }
  for (const std::string_view name : key.names) {
    if (key.type_expected.find(name) == std::string_view::npos)
      problems.push_back(label(key) + ": the type phrase does not name " + std::string(name));
    if (!key.range_expected.empty() && key.range_expected.find(name) == std::string_view::npos)
      problems.push_back(label(key) + ": the range phrase does not name " + std::string(name));
  }
  return problems;
}

// ---- the schema ---------------------------------------------------------------------------------

class Schema {
 public:
  Schema() : root_(json::parse(source_text("scenes/scene.schema.json"))) {}
  explicit Schema(json root) : root_(std::move(root)) {}
  json& root() { return root_; }

  // The schema object that lists a section's properties.
  const json& section(const std::string& name) const {
    static const std::map<std::string, std::string> kDefs = {
        {"object", "object"},
        {"style", "style"},
        {"trail", "trail"},
        {"key", "key"},
        {"gaussian key", "gaussianKey"},
        {"tour", "tour"},
        {"tour target", "tourTarget"},
        {"tour slice", "tourSlice"},
        {"label", "label"},
        {"arrow", "arrow"},
        {"overlay title", "overlayTitle"},
        {"overlay counter", "overlayCounter"},
        {"overlay axes", "overlayAxes"},
        {"overlay legend", "overlayLegend"},
        {"overlay color bar", "overlayColorBar"},
        {"slice", "slice"},
        {"slice key", "sliceKey"},
        {"schlegel", "schlegel"}};
    if (name == "scene") return root_;
    if (root_.at("properties").contains(name) && name != "objects")
      return root_.at("properties").at(name);
    if (name.rfind("shape ", 0) == 0) {
      for (const json& v : def("shape").at("oneOf"))
        if (v.contains("properties") && v["properties"]["type"]["const"] == name.substr(6))
          return v;
    }
    const json& d = def(kDefs.at(name));
    return d.contains("oneOf") ? d.at("oneOf").back() : d;  // an item's object form
  }
  // A "$ref": "#/$defs/<name>" resolved.
  const json& resolved(const json& node) const {
    if (!node.contains("$ref")) return node;
    return def(node.at("$ref").get<std::string>().substr(std::string("#/$defs/").size()));
  }

 private:
  const json& def(const std::string& name) const { return root_.at("$defs").at(name); }
  json root_;
};

std::optional<SceneKeyBound> schema_bound(const json& node, const char* inclusive,
                                          const char* exclusive) {
  if (node.contains(inclusive))
    return SceneKeyBound{node.at(inclusive).get<double>(), false, false};
  if (node.contains(exclusive)) return SceneKeyBound{node.at(exclusive).get<double>(), true, false};
  return std::nullopt;
}

// The nodes that hold a number key's JSON type and bounds: the node, or its oneOf's numeric
// branches, and the items of an array branch ("focal_length": a number, or one per step).
std::vector<const json*> number_nodes(const Schema& schema, const json& property) {
  const json& node = schema.resolved(property);
  const auto numeric = [](const json& n) {
    return n.contains("type") && (n["type"] == "number" || n["type"] == "integer");
  };
  if (numeric(node)) return {&node};
  std::vector<const json*> out;
  if (node.contains("oneOf"))
    for (const json& branch : node.at("oneOf")) {
      if (numeric(branch)) out.push_back(&branch);
      if (branch.contains("items") && numeric(branch.at("items"))) out.push_back(&branch["items"]);
    }
  return out;
}

json default_json(const SceneKey& key) {
  if (key.pair_default) return {(*key.pair_default)[0], (*key.pair_default)[1]};
  if (!key.default_value) return nullptr;
  switch (key.type) {
    case SceneKeyType::kBoolean:
      return *key.default_value != 0;
    case SceneKeyType::kName:
      return std::string(key.names[key.fallback<std::size_t>()]);
    case SceneKeyType::kInteger:
      return key.fallback<long long>();
    default:
      return *key.default_value;
  }
}

void compare_number_node(const SceneKey& key, const json& node, const std::string& where,
                         Problems& problems) {
  const char* type = key.type == SceneKeyType::kInteger ? "integer" : "number";
  if (node.value("type", "") != type)
    problems.push_back(label(key) + ": " + where + " has the type " + node.value("type", "none") +
                       "; the table has " + type);
  compare_bounds(key, schema_bound(node, "minimum", "exclusiveMinimum"),
                 schema_bound(node, "maximum", "exclusiveMaximum"), true, where, problems);
  if (node.value("multipleOf", 0.0) != key.multiple_of)
    problems.push_back(label(key) + ": " + where + " has multipleOf " +
                       number_text(node.value("multipleOf", 0.0)) + "; the table has " +
                       number_text(key.multiple_of));
}

void compare_value_node(const Schema& schema, const SceneKey& key, const json& property,
                        const std::string& where, Problems& problems) {
  const json& node = schema.resolved(property);
  if (key.type == SceneKeyType::kBoolean) {
    if (node.value("type", "") != "boolean")
      problems.push_back(label(key) + ": " + where + " is not a boolean");
  } else if (key.type == SceneKeyType::kName) {
    const std::vector<std::string> names(key.names.begin(), key.names.end());
    if (!node.contains("enum") || node.at("enum").get<std::vector<std::string>>() != names)
      problems.push_back(label(key) + ": " + where + " does not list the table's names in order");
  } else if (key.items > 0) {
    if (node.value("type", "") != "array" || node.value("minItems", -1) != key.items ||
        node.value("maxItems", -1) != key.items || !node.contains("items"))
      problems.push_back(label(key) + ": " + where + " is not a list of " +
                         std::to_string(key.items));
    else
      compare_number_node(key, node.at("items"), where + " items", problems);
  } else {
    const std::vector<const json*> nodes = number_nodes(schema, property);
    if (nodes.empty()) problems.push_back(label(key) + ": " + where + " is not a number");
    for (const json* n : nodes) compare_number_node(key, *n, where, problems);
  }
}

Problems schema_problems(const Schema& schema, const SceneKey& key) {
  Problems problems;
  for (const std::string& section : sections_of(key)) {
    const json& s = schema.section(section);
    const std::string where = "the schema's " + section + " \"" + std::string(key.name) + "\"";
    if (!s.at("properties").contains(key.name)) {
      problems.push_back(label(key) + ": " + where + " is missing");
      continue;
    }
    const json& property = s.at("properties").at(std::string(key.name));
    compare_value_node(schema, key, property, where, problems);
    const json expected = default_json(key);
    const json stated = property.value("default", json());
    if (stated != expected)
      problems.push_back(label(key) + ": " + where + " has the default " + stated.dump() +
                         "; the table has " + expected.dump());
    const auto required = s.value("required", std::vector<std::string>{});
    const bool listed = std::find(required.begin(), required.end(), key.name) != required.end();
    if (listed != key.required)
      problems.push_back(label(key) + ": " + where + (listed ? " is" : " is not") + " required");
  }
  if (sections_of(key).empty()) problems.push_back(label(key) + ": no such section or key");
  return problems;
}

// ---- the README ---------------------------------------------------------------------------------

struct ReadmeRow {
  std::string type, fallback;
};

// The README's key tables: heading → key → its type and default cells.
std::map<std::string, std::map<std::string, ReadmeRow>> readme_rows(const std::string& text) {
  std::map<std::string, std::map<std::string, ReadmeRow>> rows;
  std::istringstream in(text);
  std::string line, heading;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      heading = line.substr(line.find_first_not_of("# "));
      continue;
    }
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');)
      cells.push_back(cell.substr(1, cell.size() >= 2 ? cell.size() - 2 : 0));
    if (cells.size() < 4) continue;
    std::string key = cells[0];
    if (key.size() < 2 || key.front() != '`' || key.back() != '`') continue;
    rows[heading][key.substr(1, key.size() - 2)] = {cells[1], cells[2]};
  }
  return rows;
}

std::string readme_heading(const SceneKey& key) {
  static const std::map<std::string, std::string> kHeadings = {{"scene", "Top level"},
                                                               {"animation", "`animation`"},
                                                               {"image", "`image`"},
                                                               {"camera", "`camera`"},
                                                               {"object", "`objects`"},
                                                               {"shape", "Shapes"},
                                                               {"shape gaussian", "Gaussians"},
                                                               {"shape points", "Colour from data"},
                                                               {"style", "Style"},
                                                               {"trail", "Trails"},
                                                               {"tour", "Tours"},
                                                               {"tour slice", "Slice tours"},
                                                               {"overlay", "Overlay"},
                                                               {"overlay item", "Overlay"},
                                                               {"overlay axes", "Overlay"},
                                                               {"overlay legend", "Legend"},
                                                               {"label", "Labels"},
                                                               {"arrow", "Arrows"},
                                                               {"overlay color bar", "Overlay"},
                                                               {"slice", "Slices"},
                                                               {"slice key", "Slice keys"},
                                                               {"schlegel", "Schlegel diagrams"}};
  return kHeadings.at(std::string(key.section));
}

// The README's default cell for the key's default: 1.5, `false`, `"fade"`, `[0, 0]`.
std::string readme_default(const SceneKey& key) {
  if (key.pair_default)
    return "`[" + number_text((*key.pair_default)[0]) + ", " + number_text((*key.pair_default)[1]) +
           "]`";
  if (key.type == SceneKeyType::kBoolean) return *key.default_value ? "`true`" : "`false`";
  if (key.type == SceneKeyType::kName)
    return "`\"" + std::string(key.names[key.fallback<std::size_t>()]) + "\"`";
  return number_text(*key.default_value);
}

// Whether a default cell reads as a value the table should then have.
bool looks_like_a_default(const SceneKey& key, const std::string& cell) {
  if (cell == "`true`" || cell == "`false`" || cell.rfind("`[", 0) == 0) return true;
  for (const std::string_view name : key.names)
    if (cell == "`\"" + std::string(name) + "\"`") return true;
  return std::regex_match(cell, std::regex("-?[0-9.]+"));
}

void compare_readme_type(const SceneKey& key, const std::string& cell, const std::string& where,
                         Problems& problems) {
  const bool integer =
      cell.find("integer") != std::string::npos || cell.find("multiple of") != std::string::npos;
  const bool number = !integer && cell.find("number") != std::string::npos;
  bool right = true;
  switch (key.type) {
    case SceneKeyType::kNumber:
      right = key.items > 0 ? cell.find('[') != std::string::npos : number;
      break;
    case SceneKeyType::kInteger:
      right = integer;
      break;
    case SceneKeyType::kBoolean:
      right = cell == "boolean";
      break;
    case SceneKeyType::kName:
      for (const std::string_view name : key.names)
        right = right && cell.find("`\"" + std::string(name) + "\"`") != std::string::npos;
      right = right || cell.find("see **") != std::string::npos;
      break;
  }
  if (!right) problems.push_back(label(key) + ": " + where + " has the type \"" + cell + "\"");
  if (key.type == SceneKeyType::kNumber || key.type == SceneKeyType::kInteger)
    compare_prose(key, cell, true, where, problems);
}

Problems readme_problems(const std::map<std::string, std::map<std::string, ReadmeRow>>& rows,
                         const SceneKey& key) {
  Problems problems;
  const std::string heading = readme_heading(key);
  const std::string where = "the README's " + heading + " row `" + std::string(key.name) + "`";
  const auto section = rows.find(heading);
  if (section == rows.end() || !section->second.count(std::string(key.name)))
    return {label(key) + ": " + where + " is missing"};
  const ReadmeRow& row = section->second.at(std::string(key.name));
  compare_readme_type(key, row.type, where, problems);
  if (key.required && row.fallback != "**required**")
    problems.push_back(label(key) + ": " + where + " does not say **required**");
  if (key.default_value || key.pair_default) {
    if (row.fallback != readme_default(key))
      problems.push_back(label(key) + ": " + where + " has the default \"" + row.fallback +
                         "\"; the table has \"" + readme_default(key) + "\"");
  } else if (looks_like_a_default(key, row.fallback)) {
    problems.push_back(label(key) + ": " + where + " has the default \"" + row.fallback +
                       "\"; the table has none");
  }
  return problems;
}

// ---- the tests ----------------------------------------------------------------------------------

TEST(SceneKeyTable, KeysAreThoseTheParserReads) {
  const auto keys = scene_keys();
  std::set<std::pair<std::string, std::string>> seen;
  for (const SceneKey* key : scene_key_table()) {
    EXPECT_FALSE(sections_of(*key).empty()) << label(*key);
    for (const std::string& section : sections_of(*key)) {
      const std::vector<std::string>& names = keys.at(section);
      EXPECT_NE(std::find(names.begin(), names.end(), key->name), names.end()) << label(*key);
    }
    EXPECT_TRUE(seen.insert({std::string(key->section), std::string(key->name)}).second)
        << label(*key) << " is declared twice";
  }
}

TEST(SceneKeyTable, DefaultsAreAdmittedByTheBounds) {
  for (const SceneKey* key : scene_key_table()) {
    SCOPED_TRACE(label(*key));
    EXPECT_FALSE(key->required && (key->default_value || key->pair_default));
    if (key->pair_default) {
      for (const double v : *key->pair_default) EXPECT_TRUE(key->admits(v)) << v;
    }
    if (!key->default_value) continue;
    const double v = *key->default_value;
    EXPECT_TRUE(key->admits(v)) << v;
    if (key->type == SceneKeyType::kInteger) {
      EXPECT_EQ(v, std::round(v));
      if (key->multiple_of > 0) {
        EXPECT_EQ(std::fmod(v, key->multiple_of), 0);
      }
    }
    if (key->type == SceneKeyType::kBoolean) {
      EXPECT_TRUE(v == 0 || v == 1);
    }
    if (key->type == SceneKeyType::kName) {
      EXPECT_LT(v, static_cast<double>(key->names.size()));
    }
  }
}

TEST(SceneKeyTable, IntegerBoundsAreWholeAndExact) {
  for (const SceneKey* key : scene_key_table()) {
    if (key->type != SceneKeyType::kInteger) continue;
    ASSERT_TRUE(key->low && key->high) << label(*key);  // checked() needs both
    for (const double b : {key->low->value, key->high->value}) {
      EXPECT_EQ(b, std::round(b)) << label(*key);
      EXPECT_LE(std::abs(b), 4611686018427387904.0) << label(*key);  // 2^62: exact both ways
    }
  }
}

TEST(SceneKeyTable, PhrasesStateTheBoundsAndNames) {
  for (const SceneKey* key : scene_key_table()) {
    const Problems problems = phrase_problems(*key);
    EXPECT_TRUE(problems.empty()) << lines_of(problems);
  }
}

TEST(SceneKeyTable, SchemaStatesTheTypesBoundsAndDefaults) {
  const Schema schema;
  for (const SceneKey* key : scene_key_table()) {
    const Problems problems = schema_problems(schema, *key);
    EXPECT_TRUE(problems.empty()) << lines_of(problems);
  }
}

// Every key the schema types as a number, an integer, a boolean or a fixed set of names is in
// the table, but for colours and for those whose range is no constant.
TEST(SceneKeyTable, SchemaHasNoOtherCheckedKeys) {
  const std::set<std::pair<std::string, std::string>> kElsewhere = {
      {"key", "frame"},              // any number; the frames increase (pose_path_builder.h)
      {"gaussian key", "frame"},     // the same
      {"slice key", "frame"},        // the same (slice_builder.cpp)
      {"label", "vertex"},           // 0 … V − 1, the object's vertex count
      {"gaussian key", "cov"},       // positive definite, by its eigenvalues (gaussian_builder.cpp)
      {"shape gaussian", "cov"},     // the same
      {"shape gaussian", "method"},  // gaussian_method_names(), SceneSchema.ListsTheSameNames
      {"shape points", "color_map"}};  // color_map_names(), the same
  std::set<std::pair<std::string, std::string>> table;
  for (const SceneKey* key : scene_key_table())
    for (const std::string& section : sections_of(*key))
      table.insert({section, std::string(key->name)});
  const Schema schema;
  for (const auto& [section, keys] : scene_keys())
    for (const std::string& name : keys) {
      const json& written = schema.section(section).at("properties").at(name);
      // Colours are checked as colours (sRGB components 0 … 1), not as keys of the table.
      if (written.value("$ref", "") == "#/$defs/color") continue;
      const json& property = schema.resolved(written);
      const std::string type = property.value("type", "");
      const bool checked = type == "number" || type == "integer" || type == "boolean" ||
                           property.contains("enum") || !number_nodes(schema, property).empty();
      if (checked && !kElsewhere.count({section, name})) {
        EXPECT_TRUE(table.count({section, name}))
            << section << " " << name << " is not in the table";
      }
    }
}

TEST(SceneKeyTable, ReadmeStatesTheTypesBoundsAndDefaults) {
  const auto rows = readme_rows(source_text("scenes/README.md"));
  for (const SceneKey* key : scene_key_table()) {
    const Problems problems = readme_problems(rows, *key);
    EXPECT_TRUE(problems.empty()) << lines_of(problems);
  }
}

// The comparisons are not vacuous: a key whose bound, default or type differs from what the
// schema, the README and its phrases state is caught by each.
TEST(SceneKeyTable, ChangedKeysAreCaught) {
  const Schema schema;
  const auto rows = readme_rows(source_text("scenes/README.md"));
  SceneKey wider = scene_key::kEdgeWidth;
  wider.high = scene_key::at_most(65);
  EXPECT_FALSE(schema_problems(schema, wider).empty());
  EXPECT_FALSE(readme_problems(rows, wider).empty());
  EXPECT_FALSE(phrase_problems(wider).empty());
  SceneKey open = scene_key::kCameraMargin;
  open.high = scene_key::at_most(0.5);  // ≤ instead of <
  EXPECT_FALSE(schema_problems(schema, open).empty());
  EXPECT_FALSE(readme_problems(rows, open).empty());
  SceneKey other_default = scene_key::kFps;
  other_default.default_value = 24;
  EXPECT_FALSE(schema_problems(schema, other_default).empty());
  EXPECT_FALSE(readme_problems(rows, other_default).empty());
  SceneKey integer = scene_key::kOpacity;
  integer.type = SceneKeyType::kInteger;
  EXPECT_FALSE(schema_problems(schema, integer).empty());
  EXPECT_FALSE(readme_problems(rows, integer).empty());
  // A guard bound need not be in the README, but must be in the schema.
  Schema unguarded(schema);
  unguarded.root()["$defs"]["style"]["properties"]["edge_width"].erase("maximum");
  EXPECT_FALSE(schema_problems(unguarded, scene_key::kEdgeWidth).empty());
}

// The enums that a name key's index is cast to list their values in the order of its names.
TEST(SceneKeyTable, NamesAreInTheOrderOfTheirEnums) {
  using namespace scene_key;
  EXPECT_EQ(kDepthCueNames[static_cast<int>(DepthCue::kNone)], "none");
  EXPECT_EQ(kDepthCueNames[static_cast<int>(DepthCue::kFade)], "fade");
  EXPECT_EQ(kDepthCueNames[static_cast<int>(DepthCue::kHue)], "hue");
  EXPECT_EQ(kProjectionNames[static_cast<int>(ProjectionKind::kPerspective)], "perspective");
  EXPECT_EQ(kProjectionNames[static_cast<int>(ProjectionKind::kOrthographic)], "orthographic");
  EXPECT_EQ(kAnchorNames[static_cast<int>(Anchor::kTopLeft)], "top-left");
  EXPECT_EQ(kAnchorNames[static_cast<int>(Anchor::kCenter)], "center");
  EXPECT_EQ(kAnchorNames[static_cast<int>(Anchor::kBottomRight)], "bottom-right");
  EXPECT_EQ(std::size(kAnchorNames), 9u);
  for (const std::string_view name : kInterpolationNames)
    EXPECT_TRUE(parse_rotation_interpolation(std::string(name)).has_value()) << name;
}

// scene.h takes its defaults from the table: the built types say what a scene without the key
// gets.
TEST(SceneKeyTable, SceneDefaultsAreTheTables) {
  using namespace scene_key;
  const ObjectStyle style;
  EXPECT_EQ(style.edge_width_px, kEdgeWidth.fallback<float>());
  EXPECT_EQ(style.depth_cue, DepthCue::kFade);
  EXPECT_EQ(style.face_opacity, 0.0f);
  const ImageSettings image;
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.antialias, 2);
  const Camera camera;
  EXPECT_EQ(camera.kind, ProjectionKind::kPerspective);
  EXPECT_EQ(camera.margin, 0.08);
  EXPECT_EQ(AnimationSettings{}.fps, 30.0);
  EXPECT_EQ(Trail{}.dot_radius_px, 2.0f);
}

}  // namespace
}  // namespace ndr
