// The three descriptions of the format agree: the keys the parser reads (scene_keys.h), the JSON
// Schema (scenes/scene.schema.json) and the documentation (scenes/README.md).
#include <gtest/gtest.h>
#include <ndrender/math/easing.h>
#include <ndrender/math/gaussian_interpolation.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/scene/scene_keys.h>
#include <ndrender/scene/shape_type.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace ndr {
namespace {

using nlohmann::json;

std::string read(const std::string& relative) {
  std::ifstream in(std::filesystem::path(NDRENDER_SOURCE_DIR) / relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> property_names(const json& schema_object) {
  std::set<std::string> names;
  for (const auto& [key, value] : schema_object.at("properties").items()) names.insert(key);
  return names;
}

std::set<std::string> as_set(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

class SceneSchema : public testing::Test {
 protected:
  json schema_ = json::parse(read("scenes/scene.schema.json"));
  const json& def(const char* name) const { return schema_.at("$defs").at(name); }
  const json& shape_variant(const std::string& type) const {
    for (const json& v : def("shape").at("oneOf"))
      if (v.contains("properties") && v["properties"]["type"]["const"] == type) return v;
    throw std::runtime_error("no schema variant for shape type " + type);
  }
};

TEST_F(SceneSchema, ListsExactlyTheParsersKeys) {
  const auto keys = scene_keys();
  EXPECT_EQ(property_names(schema_), as_set(keys.at("scene")));
  for (const char* section : {"animation", "image", "camera"})
    EXPECT_EQ(property_names(schema_.at("properties").at(section)), as_set(keys.at(section)))
        << section;
  EXPECT_EQ(property_names(def("object")), as_set(keys.at("object")));
  EXPECT_EQ(property_names(def("style")), as_set(keys.at("style")));
  EXPECT_EQ(property_names(def("trail")), as_set(keys.at("trail")));
  EXPECT_EQ(property_names(def("key")), as_set(keys.at("key")));
  EXPECT_EQ(property_names(def("gaussianKey")), as_set(keys.at("gaussian key")));
  EXPECT_EQ(property_names(def("tour")), as_set(keys.at("tour")));
  EXPECT_EQ(property_names(def("tourTarget")), as_set(keys.at("tour target")));
  EXPECT_EQ(property_names(def("slice")), as_set(keys.at("slice")));
  EXPECT_EQ(property_names(def("sliceKey")), as_set(keys.at("slice key")));
  EXPECT_EQ(property_names(def("schlegel")), as_set(keys.at("schlegel")));
  for (const std::string& type : shape_type_names())
    EXPECT_EQ(property_names(shape_variant(type)), as_set(keys.at("shape " + type))) << type;
  EXPECT_EQ(property_names(schema_.at("properties").at("overlay")), as_set(keys.at("overlay")));
  EXPECT_EQ(property_names(def("label")), as_set(keys.at("label")));
  EXPECT_EQ(property_names(def("arrow")), as_set(keys.at("arrow")));
  // Each item's object form (the last of its oneOf).
  for (const auto& [name, section] :
       std::vector<std::pair<const char*, const char*>>{{"overlayTitle", "overlay title"},
                                                        {"overlayCounter", "overlay counter"},
                                                        {"overlayAxes", "overlay axes"},
                                                        {"overlayLegend", "overlay legend"},
                                                        {"overlayColorBar", "overlay color bar"}})
    EXPECT_EQ(property_names(def(name).at("oneOf").back()), as_set(keys.at(section))) << name;
}

TEST_F(SceneSchema, ListsTheSameNames) {
  EXPECT_EQ(
      as_set(schema_.at("properties").at("camera").at("properties").at("interpolation").at("enum")),
      as_set(interpolation_names()));
  EXPECT_EQ(as_set(shape_variant("gaussian").at("properties").at("method").at("enum")),
            as_set(gaussian_method_names()));
  EXPECT_EQ(as_set(def("ease").at("oneOf").at(0).at("enum")), as_set(Easing::names()));
  // The string shorthand lists the shapes that need no further keys.
  std::set<std::string> shorthand = as_set(def("shape").at("oneOf").at(0).at("enum"));
  EXPECT_EQ(shorthand, (std::set<std::string>{"hypercube", "simplex", "cross-polytope", "24-cell",
                                              "120-cell", "600-cell"}));
}

TEST(SceneKeys, InterpolationNamesAreThoseOfPosePath) {
  for (const std::string& name : interpolation_names()) {
    const auto method = parse_rotation_interpolation(name);
    ASSERT_TRUE(method.has_value()) << name;
    EXPECT_EQ(to_string(*method), name);
  }
}

TEST(SceneReadme, DocumentsEveryKeyAndName) {
  const std::string readme = read("scenes/README.md");
  for (const auto& [section, keys] : scene_keys())
    for (const std::string& key : keys)
      EXPECT_NE(readme.find("`" + key + "`"), std::string::npos) << section << ": " << key;
  for (const std::string& type : shape_type_names())
    EXPECT_NE(readme.find("`" + type + "`"), std::string::npos) << type;
  for (const std::string& name : interpolation_names())
    EXPECT_NE(readme.find("`\"" + name + "\"`"), std::string::npos) << name;
  for (const std::string& name : gaussian_method_names())
    EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name;
  for (const std::string& name : Easing::names())
    EXPECT_NE(readme.find("`\"" + name + "\"`"), std::string::npos) << name;
}

TEST(SceneReadme, ListsEveryCommittedScene) {
  const std::string readme = read("scenes/README.md");
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(NDRENDER_SOURCE_DIR) / "scenes")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".json" && !name.ends_with(".schema.json")) {
      EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name;
    }
  }
}

}  // namespace
}  // namespace ndr
