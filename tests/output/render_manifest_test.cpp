// RenderManifest: the scene hash covers the files a scene reads, the manifest round-trips, and
// differences() names what changed.
#include <gtest/gtest.h>
#include <ndrender/output/render_manifest.h>
#include <ndrender/scene/scene_loader.h>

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

}  // namespace
}  // namespace ndr
