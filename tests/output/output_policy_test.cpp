// OutputPolicy: claim_output_folder creates the folder and writes the manifest, refuses another
// render's folder under resume (and writes nothing then), reports frames outside the animation as
// a warning value (printing nothing), and clean removes an earlier render's files only.
// Frame files here are empty files with frame names: the policy looks at names, not pixels.
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/output_policy.h>
#include <ndrender/scene/scene_loader.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;

// 6 frames, 160×120.
const std::string kTesseractScene =
    std::string(NDRENDER_SOURCE_DIR) + "/tests/golden/tesseract_trail/scene.json";

class OutputPolicy : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(testing::TempDir()) / ("ndr_output_policy_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    scene_ = load_scene(kTesseractScene);
  }
  void TearDown() override { fs::remove_all(root_); }

  OutputRequest request(const std::string& folder) const {
    OutputRequest r;
    r.folder = root_ / folder;
    return r;
  }
  static void touch(const fs::path& p) { std::ofstream(p) << "x"; }
  static std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  fs::path root_;
  Scene scene_;
};

TEST_F(OutputPolicy, CreatesTheFolderAndWritesTheManifest) {
  OutputRequest r = request("a/b");
  r.resume = true;
  const ClaimedOutput claimed = claim_output_folder(scene_, r);
  EXPECT_EQ(claimed.dir, root_ / "a/b");
  EXPECT_TRUE(claimed.resume);  // no manifest yet: the frames there are trusted
  EXPECT_TRUE(claimed.removed.empty());
  EXPECT_TRUE(claimed.warnings.empty());
  const auto manifest = read_manifest(claimed.dir);
  ASSERT_TRUE(manifest);
  EXPECT_TRUE(manifest->differences(describe_render(scene_, ImageFormat::kPng, 8)).empty());
}

TEST_F(OutputPolicy, ResumeRefusesAnotherRendersFolderAndWritesNothing) {
  claim_output_folder(scene_, request("f"));
  const std::string before = [&] {
    std::ifstream in(root_ / "f" / kManifestName);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  Scene larger = scene_;
  larger.image.width = 320;
  OutputRequest r = request("f");
  r.resume = true;
  r.format = ImageFormat::kExr;
  try {
    claim_output_folder(larger, r);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, (root_ / "f" / kManifestName).string());
    EXPECT_EQ(e.message(),
              "--resume: this folder holds another render: the image size (160×120 → 320×120), "
              "the format (png 8 bit → exr 32 bit) changed; expected the same scene, size and "
              "format (rerun with --clean instead of --resume to start over)");
  }
  std::ifstream in(root_ / "f" / kManifestName);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), before);
  // Without resume the folder is taken over: the manifest now says this render.
  r.resume = false;
  EXPECT_FALSE(claim_output_folder(larger, r).resume);
  EXPECT_EQ(read_manifest(root_ / "f")->width, 320);
}

TEST_F(OutputPolicy, FramesOutsideTheAnimationAreAWarningNotAPrint) {
  fs::create_directories(root_ / "w");
  for (int f : {2, 6, 7}) touch(frame_path(root_ / "w", f, 8, "png"));
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const ClaimedOutput claimed = claim_output_folder(scene_, request("w"));
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(claimed.warnings,
            std::vector<std::string>{(root_ / "w").string() +
                                     " holds 2 frame files outside this animation's frames 0-5 "
                                     "(the first is frame_0006.png); render --clean removes them, "
                                     "or use another folder"});
}

TEST_F(OutputPolicy, CleanRemovesAnEarlierRendersFilesOnly) {
  const fs::path dir = root_ / "c";
  claim_output_folder(scene_, request("c"));
  for (int f : {0, 9}) touch(frame_path(dir, f, 10, "png"));
  touch(dir / ".frame_0003.a1b2c3.tmp.png");
  touch(dir / "notes.txt");
  OutputRequest r = request("c");
  r.clean = true;
  const ClaimedOutput claimed = claim_output_folder(scene_, r);
  EXPECT_EQ(claimed.removed,
            (std::vector<fs::path>{dir / ".frame_0003.a1b2c3.tmp.png", dir / "frame_0000.png",
                                   dir / "frame_0009.png", dir / kManifestName}));
  EXPECT_TRUE(claimed.warnings.empty());  // frame_0009 is gone
  EXPECT_EQ(names(dir), (std::vector<std::string>{kManifestName, "notes.txt"}));
}

TEST_F(OutputPolicy, AFileInTheWayIsAnOutputError) {
  touch(root_ / "file");
  try {
    claim_output_folder(scene_, request("file"));
    FAIL() << "expected an OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.path(), (root_ / "file").string());
    EXPECT_EQ(e.message().rfind("cannot create the output folder", 0), 0u) << e.message();
  }
}

TEST_F(OutputPolicy, RemoveStaleTemporariesOfTheSelectedFramesOnly) {
  const fs::path dir = root_ / "t";
  fs::create_directories(dir);
  touch(dir / ".frame_0001.a1b2c3.tmp.png");
  touch(dir / ".frame_0002.d4e5f6.tmp.png");
  touch(frame_path(dir, 1, 6, "png"));
  EXPECT_EQ(remove_stale_temporaries(dir, {0, 1}, 6, "png"),
            std::vector<fs::path>{dir / ".frame_0001.a1b2c3.tmp.png"});
  EXPECT_EQ(names(dir), (std::vector<std::string>{".frame_0002.d4e5f6.tmp.png", "frame_0001.png"}));
}

}  // namespace
}  // namespace ndr
