// All the errors at once (core/input_errors.h): loading a scene finds every error of the text in
// one pass — wrong types, missing keys, unknown keys — and of the built objects, and reports them
// in the order of the file, at most kMaxReportedErrors of them; the first is what a one-error
// reader (render, Python) sees.
#include <gtest/gtest.h>
#include <ndrender/core/input_errors.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace ndr {
namespace {

// Every error that parsing and building `text` reports: one (as thrown) or all of InputErrors.
std::vector<InputError> errors_of(const std::string& text, std::size_t* found = nullptr) {
  try {
    build_scene(parse_scene(text, "errors.json"));
  } catch (const InputErrors& e) {
    if (found) *found = e.found();
    EXPECT_STREQ(e.what(), e.errors().front().what());  // the first, for one-error readers
    return e.errors();
  } catch (const InputError& e) {
    if (found) *found = 1;
    return {e};
  }
  return {};
}

std::vector<std::string> places(const std::vector<InputError>& errors) {
  std::vector<std::string> out;
  for (const InputError& e : errors)
    out.push_back(std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + " " +
                  e.where().json_path);
  return out;
}

TEST(SceneErrors, AnUnknownKeyBeforeATypeErrorComesFirst) {
  // The parser met the type error first (it reads "image" before it looks for unknown keys).
  const std::vector<InputError> errors = errors_of(R"({
  "dim": 4,
  "colour": 1,
  "image": {"width": "wide"},
  "objects": [{"shape": "hypercube"}]
})");
  EXPECT_EQ(places(errors), (std::vector<std::string>{"3:3 /colour", "4:22 /image/width"}));
  EXPECT_NE(errors[0].message().find("unknown key \"colour\""), std::string::npos);
}

TEST(SceneErrors, EveryErrorOfTheTextInItsOrder) {
  const std::vector<InputError> errors = errors_of(R"({
  "dim": 4,
  "bogus_top": 1,
  "image": {"width": "wide", "height": 10, "colour": 2},
  "objects": [
    {"shape": "hypercube", "style": {"opacity": "x", "edge_colour": "#ff0000"},
     "keys": [{"frame": "a"}, {"rotations": [[0, 1, "z"]]}]},
    {"shape": {"type": "mesh", "vertices": [[0,0,0,0],[1,"1",0,0]], "edges": [[0, 1, 2]], "facez": 1}},
    {"style": {}}
  ]
})");
  EXPECT_EQ(places(errors),
            (std::vector<std::string>{
                "3:3 /bogus_top", "4:22 /image/width", "4:44 /image/colour",
                "6:49 /objects/0/style/opacity", "6:54 /objects/0/style/edge_colour",
                "7:25 /objects/0/keys/0/frame", "7:31 /objects/0/keys/1",
                "7:53 /objects/0/keys/1/rotations/0/2", "8:58 /objects/1/shape/vertices/1/1",
                "8:79 /objects/1/shape/edges/0", "8:91 /objects/1/shape/facez", "9:5 /objects/2"}));
}

TEST(SceneErrors, AValueCutShortHidesNoKnownKeyAsUnknown) {
  // The shape's type is wrong, so its other keys are never read: they are not "unknown keys".
  const std::vector<InputError> errors = errors_of(R"({"dim": 4, "objects": [
    {"shape": {"type": "hypercub", "vertices": [[0]], "edges": []}, "styel": {}}]})");
  EXPECT_EQ(places(errors),
            (std::vector<std::string>{"2:24 /objects/0/shape/type", "2:69 /objects/0/styel"}));
}

TEST(SceneErrors, KeepsTheFirstTwentyOfAMillion) {
  // 30'000 wrong numbers, an unknown key before them and one after: the 20 first in the file.
  std::string vertices = "[";
  for (int i = 0; i < 30'000; ++i) vertices += std::string(i ? "," : "") + "[0, 0, 0, \"x\"]";
  vertices += "]";
  std::size_t found = 0;
  const std::vector<InputError> errors = errors_of(
      "{\"dim\": 4, \"early\": 1, \"objects\": [{\"shape\": {\"type\": \"mesh\", "
      "\"vertices\": " +
          vertices + ", \"late\": 1}}]}",
      &found);
  ASSERT_EQ(errors.size(), kMaxReportedErrors);
  EXPECT_EQ(found, 30'002u);
  EXPECT_EQ(errors[0].where().json_path, "/early");
  EXPECT_EQ(errors[1].where().json_path, "/objects/0/shape/vertices/0/3");
  EXPECT_EQ(errors[19].where().json_path, "/objects/0/shape/vertices/18/3");
}

TEST(SceneErrors, TheBuilderReportsEachObjectsError) {
  // Well-formed, but three objects and the image are wrong in what their values mean.
  const std::vector<InputError> errors = errors_of(R"({"dim": 4,
  "image": {"width": 0},
  "objects": [
    {"shape": {"type": "hypercube", "scale": -1}},
    {"shape": "simplex"},
    {"shape": {"type": "mesh", "vertices": [[0, 0, 0, 0]], "edges": [[0, 5]]}},
    {"shape": "hypercube", "style": {"opacity": 7}}]})");
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].where().json_path, "/image/width");
  EXPECT_EQ(errors[1].where().json_path, "/objects/0/shape/scale");
  EXPECT_EQ(errors[2].where().json_path, "/objects/2/shape/edges/0/1");
  EXPECT_EQ(errors[3].where().json_path, "/objects/3/style/opacity");
}

TEST(SceneErrors, RandomErrorsAreEachReportedAtTheirPlace) {
  // The rule on other inputs: a valid scene with K of its values replaced by wrong ones and
  // unknown keys added at random; each is reported once, at its line, in the order of the file.
  const unsigned seed = 33;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 random(seed);
  // One slot a line: a correct value, or (index 1) one of the wrong ones.
  const std::vector<std::vector<std::string>> slots = {
      {"\"animation\": {\"frames\": 10},", "\"animation\": {\"frames\": \"ten\"},"},
      {"\"image\": {\"width\": 64,", "\"image\": {\"width\": true,"},
      {"  \"height\": 48},", "  \"height\": [48]},"},
      {"\"camera\": {\"margin\": 0.1},", "\"camera\": {\"margn\": 0.1},"},
      {"\"overlay\": {\"title\": \"t\"},", "\"overlay\": {\"title\": 5},"},
      {"\"objects\": [{\"shape\": \"hypercube\",", "\"objects\": [{\"shape\": \"cube\","},
      {"  \"style\": {\"opacity\": 0.5},", "  \"style\": {\"opacity\": \"half\"},"},
      {"  \"keys\": [{\"frame\": 0},", "  \"keys\": [{\"frame\": null},"},
      {"    {\"frame\": 9, \"rotations\": [[0, 3, 90]]}]},",
       "    {\"frame\": 9, \"rotations\": [[0, 3]]}]},"},
      {"  {\"shape\": \"simplex\", \"name\": \"s\"}]",
       "  {\"shape\": \"simplex\", \"nam\": \"s\"}]"}};
  for (int trial = 0; trial < 200; ++trial) {
    std::string text = "{\"dim\": 4,\n";
    std::vector<int> wrong_lines;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      const bool wrong = random() % 3 == 0;
      text += slots[k][wrong ? 1 : 0] + "\n";
      if (wrong) wrong_lines.push_back(static_cast<int>(k) + 2);
    }
    text += "}";
    std::vector<int> lines;
    for (const InputError& e : errors_of(text)) lines.push_back(e.where().line);
    ASSERT_EQ(lines, wrong_lines) << text;
  }
}

}  // namespace
}  // namespace ndr
