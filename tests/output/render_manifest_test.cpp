// RenderManifest: the scene hash covers the files a scene reads (or the text a scene was built
// from), the manifest round-trips, differences() names what changed, and the reader
// (core/json_reader.h) refuses, at the place, a manifest whose values are not what ndrender writes.
#include <gtest/gtest.h>
#include <ndrender/core/input_file.h>
#include <ndrender/output/render_manifest.h>
#include <ndrender/scene/scene_loader.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace ndr {
namespace {

namespace fs = std::filesystem;
const std::string kSource = NDRENDER_SOURCE_DIR;

TEST(RenderManifest, HashCoversTheOffFileTheSceneReads) {
  const fs::path dir = fs::temp_directory_path() / "ndrender_manifest_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "data");
  fs::copy_file(kSource + "/scenes/off_polytope.json", dir / "scene.json");
  fs::copy_file(kSource + "/scenes/data/duoprism_5_6.off", dir / "data/duoprism_5_6.off");
  const RenderManifest before =
      describe_render(load_scene(dir / "scene.json"), ImageFormat::kPng, 8);
  // The same geometry with a comment line more: the scene file is untouched, the OFF is not.
  { std::ofstream(dir / "data/duoprism_5_6.off", std::ios::app) << "# edited\n"; }
  const RenderManifest after =
      describe_render(load_scene(dir / "scene.json"), ImageFormat::kPng, 8);
  EXPECT_NE(before.scene_hash, after.scene_hash);
  EXPECT_EQ(after.differences(before), std::vector<std::string>{"the scene (or a file it reads)"});

  write_manifest(dir, after);
  const auto read = read_manifest(dir);
  ASSERT_TRUE(read);
  EXPECT_TRUE(read->differences(after).empty());
  EXPECT_EQ(read->count, after.count);
  fs::remove_all(dir);
}

TEST(RenderManifest, NamesSizeAndFormatChanges) {
  const Scene scene = load_scene(kSource + "/tests/golden/tesseract_trail/scene.json");
  const RenderManifest png = describe_render(scene, ImageFormat::kPng, 8);
  Scene larger = scene;
  larger.image.width = 320;
  const auto changed = describe_render(larger, ImageFormat::kExr, 8).differences(png);
  ASSERT_EQ(changed.size(), 2u);
  EXPECT_EQ(changed[0], "the image size (160×120 → 320×120)");
  EXPECT_EQ(changed[1], "the format (png 8 bit → exr 32 bit)");
}

TEST(RenderManifest, SceneTextHashesLikeItsFile) {
  const std::string file = kSource + "/scenes/off_polytope.json";  // reads an OFF file
  const Scene scene = load_scene(file);
  const SceneText same{read_input_file(file, "scene file"), kSource + "/scenes"};
  EXPECT_EQ(describe_render(scene, ImageFormat::kPng, 8, same).scene_hash,
            describe_render(scene, ImageFormat::kPng, 8).scene_hash);
  const SceneText edited{same.text + "\n", same.directory};
  EXPECT_NE(describe_render(scene, ImageFormat::kPng, 8, edited).scene_hash,
            describe_render(scene, ImageFormat::kPng, 8).scene_hash);
}

class ManifestReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ndrender_manifest_reader_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The manifest ndrender writes, with `field` (a line of it) replaced by `replacement`.
  std::string manifest(const std::string& field = "", const std::string& replacement = "") const {
    std::string text =
        "{\n  \"ndrender\": \"0.1.0\",\n  \"scene\": \"fnv1a64:0123456789abcdef\",\n"
        "  \"frames\": {\n    \"first\": 0,\n    \"last\": 59,\n    \"count\": 60\n  },\n"
        "  \"width\": 960,\n  \"height\": 720,\n  \"format\": \"png\",\n  \"bits\": 8\n}\n";
    if (!field.empty()) {
      const std::size_t at = text.find(field);
      EXPECT_NE(at, std::string::npos) << field;
      text.replace(at, field.size(), replacement);
    }
    return text;
  }
  // The error read_manifest throws for `text`, or "" when it reads it.
  std::string error_for(const std::string& text) const {
    { std::ofstream(dir_ / kManifestName) << text; }
    try {
      read_manifest(dir_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(ManifestReader, ReadsWhatNdrenderWrites) {
  EXPECT_EQ(error_for(manifest()), "");
  const auto m = read_manifest(dir_);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->count, 60);
  EXPECT_EQ(m->width, 960);
  EXPECT_EQ(m->format, "png");
  // A whole number written as a float is that number; a key of a later version is no error.
  EXPECT_EQ(error_for(manifest("\"width\": 960", "\"width\": 960.0, \"later\": 1")), "");
  EXPECT_EQ(read_manifest(dir_)->width, 960);
}

TEST_F(ManifestReader, RefusesOutOfRangeAndFractionalNumbersAtTheirPlace) {
  const std::string file = (dir_ / kManifestName).string();
  const std::string remedy = " (remove the manifest, or use render --clean)";
  EXPECT_EQ(error_for(manifest("\"width\": 960", "\"width\": 1e300")),
            file +
                ":9:12: /width: \"width\" is 1e300, too large; expected a width in pixels 1 … "
                "2147483647" +
                remedy);
  EXPECT_EQ(error_for(manifest("\"width\": 960", "\"width\": 4294967296")),
            file +
                ":9:12: /width: \"width\" is 4294967296; expected a width in pixels 1 … "
                "2147483647" +
                remedy);
  EXPECT_EQ(error_for(manifest("\"count\": 60", "\"count\": 59.5")),
            file +
                ":7:14: /frames/count: \"count\" is 59.5, not a whole number; expected a frame "
                "count 1 … 1000000" +
                remedy);
  EXPECT_EQ(error_for(manifest("\"first\": 0", "\"first\": -1")),
            file + ":5:14: /frames/first: \"first\" is -1; expected a frame 0 … 999999" + remedy);
  EXPECT_EQ(error_for(manifest("\"bits\": 8", "\"bits\": 12")),
            file + ":12:11: /bits: \"bits\" is 12; expected 8, 16 or 32 bits" + remedy);
}

TEST_F(ManifestReader, RefusesMissingKeysWrongTypesAndNonJson) {
  const std::string file = (dir_ / kManifestName).string();
  EXPECT_NE(error_for(manifest(",\n  \"bits\": 8", ""))
                .find(file + ":1:1: the render manifest has no \"bits\"; expected what `ndrender "
                             "render` writes (remove the manifest, or use render --clean)"),
            std::string::npos);
  EXPECT_NE(error_for(manifest("\"format\": \"png\"", "\"format\": \"gif\""))
                .find("\"format\" is the string \"gif\"; expected one of png, exr, tif, svg, pdf"),
            std::string::npos);
  EXPECT_NE(error_for(manifest("\"width\": 960", "\"width\": \"960\""))
                .find("\"width\" is the string \"960\""),
            std::string::npos);
  EXPECT_NE(error_for("[1, 2]").find(file + ":1:1: the render manifest is an array of 2"),
            std::string::npos);
  const std::string not_json = error_for("{\"ndrender\": ");
  EXPECT_EQ(not_json.rfind(file + ":1:", 0), 0u) << not_json;
  EXPECT_NE(not_json.find("(remove the manifest, or use render --clean)"), std::string::npos);
}

TEST_F(ManifestReader, ReadsThePixelScaleAndDpiWhenRecorded) {
  const std::string file = (dir_ / kManifestName).string();
  const std::string remedy = " (remove the manifest, or use render --clean)";
  // A manifest of an older version has neither: they read as unknown, never as a value.
  EXPECT_EQ(error_for(manifest()), "");
  EXPECT_FALSE(read_manifest(dir_)->pixel_scale);
  EXPECT_FALSE(read_manifest(dir_)->dpi);
  EXPECT_EQ(error_for(manifest("\"bits\": 8", "\"bits\": 8, \"pixel_scale\": 0.5, \"dpi\": 300")),
            "");
  EXPECT_EQ(read_manifest(dir_)->pixel_scale, 0.5);
  EXPECT_EQ(read_manifest(dir_)->dpi, 300.0);
  EXPECT_EQ(error_for(manifest("\"bits\": 8", "\"bits\": 8, \"pixel_scale\": 1e-300")),
            file +
                ":12:29: /pixel_scale: \"pixel_scale\" is 1e-300; expected a pixel scale "
                "0.015625 … 64" +
                remedy);
  EXPECT_EQ(error_for(manifest("\"bits\": 8", "\"bits\": 8, \"dpi\": 0.001")),
            file +
                ":12:21: /dpi: \"dpi\" is 0.001; expected 0 (none) or a resolution in dpi "
                "1 … 1e+06" +
                remedy);
}

TEST_F(ManifestReader, RefusesFramesOutOfOrder) {
  const std::string file = (dir_ / kManifestName).string();
  EXPECT_EQ(error_for(manifest("\"last\": 59", "\"last\": 60")),
            file +
                ":4:13: /frames: \"frames\" are 0 … 60 of 60; expected first ≤ last < count "
                "(remove the manifest, or use render --clean)");
  EXPECT_NE(error_for(manifest("\"first\": 0", "\"first\": 60")), "");
  EXPECT_EQ(error_for(manifest("\"first\": 0", "\"first\": 7")), "");  // a part is allowed
}

TEST(RenderManifest, WrittenAndReadBackIsTheSame) {
  RenderManifest m;
  m.version = "0.1.0";
  m.scene_hash = "fnv1a64:0123456789abcdef";
  m.first = 0;
  m.last = 9;
  m.count = 10;
  m.width = 17;
  m.height = 2147483647;
  m.format = "tif";
  m.bits = 16;
  for (const std::optional<double> scale :
       {std::optional<double>(1.0 / 3), std::optional<double>(), std::optional<double>(64.0)}) {
    m.pixel_scale = scale;
    m.dpi = scale ? std::optional<double>(72.27) : std::nullopt;
    EXPECT_EQ(parse_manifest(manifest_text(m), "m.json"), m) << manifest_text(m);
  }
}

}  // namespace
}  // namespace ndr
