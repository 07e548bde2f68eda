// OutputPolicy: claim_output_folder creates the folder and writes the manifest, refuses another
// render's folder under resume (and writes nothing then), trusts nothing under resume without a
// manifest, reports frames outside the animation as a warning value (printing nothing), and clean
// removes only what the manifest records as an earlier render's own (only its shard's frames for
// a shard; only temporaries without a manifest). Frame files here are empty files with frame
// names: the policy looks at names, not pixels.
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
#include <tuple>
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
  EXPECT_FALSE(claimed.resume);  // no manifest yet: nothing there is trusted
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
                                     "(the first is frame_0006.png), which this render's manifest "
                                     "does not record, so render --clean keeps them: remove them, "
                                     "or use another folder"});
}

TEST_F(OutputPolicy, CleanRemovesTheFramesTheManifestRecordsOnly) {
  const fs::path dir = root_ / "c";
  claim_output_folder(scene_, request("c"));  // a 6-frame PNG render's manifest
  for (int f : {0, 5, 9}) touch(frame_path(dir, f, 10, "png"));
  touch(dir / "frame_0001.exr");   // another format: not the manifest's
  touch(dir / "frame_00002.png");  // five digits: not a name this render gives
  touch(dir / ".frame_0003.a1b2c3.tmp.png");
  touch(dir / "notes.txt");
  OutputRequest r = request("c");
  r.clean = true;
  const ClaimedOutput claimed = claim_output_folder(scene_, r);
  EXPECT_EQ(claimed.removed,
            (std::vector<fs::path>{dir / ".frame_0003.a1b2c3.tmp.png", dir / "frame_0000.png",
                                   dir / "frame_0005.png", dir / kManifestName}));
  // frame_0009 is not the 6-frame render's own: kept, and warned about.
  ASSERT_EQ(claimed.warnings.size(), 1u);
  EXPECT_NE(claimed.warnings[0].find("1 frame files outside"), std::string::npos);
  EXPECT_EQ(names(dir), (std::vector<std::string>{"frame_00002.png", "frame_0001.exr",
                                                  "frame_0009.png", kManifestName, "notes.txt"}));
}

TEST_F(OutputPolicy, CleanOfAShardRemovesOnlyThatShardsFrames) {
  const fs::path dir = root_ / "s";
  claim_output_folder(scene_, request("s"));
  for (int f = 0; f < 6; ++f) touch(frame_path(dir, f, 6, "png"));
  touch(dir / ".frame_0002.a1b2c3.tmp.png");
  touch(dir / ".frame_0003.d4e5f6.tmp.png");
  touch(dir / ".v.g7h8i9.tmp.mp4");  // a video's: only for a clean of the whole animation
  OutputRequest r = request("s");
  r.clean = true;
  r.frames = std::vector<int>{1, 3, 5};  // shard 1/2
  const ClaimedOutput claimed = claim_output_folder(scene_, r);
  EXPECT_EQ(claimed.removed,
            (std::vector<fs::path>{dir / ".frame_0003.d4e5f6.tmp.png", dir / "frame_0001.png",
                                   dir / "frame_0003.png", dir / "frame_0005.png"}));
  EXPECT_EQ(names(dir), (std::vector<std::string>{".frame_0002.a1b2c3.tmp.png", ".v.g7h8i9.tmp.mp4",
                                                  "frame_0000.png", "frame_0002.png",
                                                  "frame_0004.png", kManifestName}));
}

TEST_F(OutputPolicy, CleanWithoutAManifestRemovesOnlyTemporariesAndSaysSo) {
  const fs::path dir = root_ / "n";
  fs::create_directories(dir);
  for (int f : {0, 1}) touch(frame_path(dir, f, 6, "png"));
  touch(dir / "frame_0002.png.bak");
  touch(dir / ".frame_0001.a1b2c3.tmp.png");
  touch(dir / ".preview.Zz09Aa.tmp.gif");
  OutputRequest r = request("n");
  r.clean = true;
  const ClaimedOutput claimed = claim_output_folder(scene_, r);
  EXPECT_EQ(claimed.removed, (std::vector<fs::path>{dir / ".frame_0001.a1b2c3.tmp.png",
                                                    dir / ".preview.Zz09Aa.tmp.gif"}));
  EXPECT_EQ(claimed.warnings,
            std::vector<std::string>{"--clean: " + dir.string() +
                                     " has no manifest (ndrender.json) to say which frame files "
                                     "are a render's own, so it removed only temporaries and kept "
                                     "its 2 frame files"});
  EXPECT_EQ(names(dir), (std::vector<std::string>{"frame_0000.png", "frame_0001.png",
                                                  "frame_0002.png.bak", kManifestName}));
}

TEST_F(OutputPolicy, CleanRemovesAManifestThatCannotBeReadButNoFrames) {
  const fs::path dir = root_ / "b";
  fs::create_directories(dir);
  touch(frame_path(dir, 0, 6, "png"));
  std::ofstream(dir / kManifestName) << "{not json";
  OutputRequest r = request("b");
  r.clean = true;
  const ClaimedOutput claimed = claim_output_folder(scene_, r);
  EXPECT_EQ(claimed.removed, std::vector<fs::path>{dir / kManifestName});
  ASSERT_EQ(claimed.warnings.size(), 1u);
  EXPECT_NE(claimed.warnings[0].find("has no readable manifest"), std::string::npos);
  EXPECT_TRUE(fs::exists(frame_path(dir, 0, 6, "png")));
  EXPECT_TRUE(read_manifest(dir));  // this render's, written afresh
}

TEST_F(OutputPolicy, ResumeWithoutAManifestTrustsNothingAndSaysSo) {
  const fs::path dir = root_ / "r";
  fs::create_directories(dir);
  for (int f : {0, 1, 2}) touch(frame_path(dir, f, 6, "png"));
  OutputRequest r = request("r");
  r.resume = true;
  const ClaimedOutput claimed = claim_output_folder(scene_, r);
  EXPECT_FALSE(claimed.resume);
  EXPECT_EQ(claimed.warnings,
            std::vector<std::string>{"--resume: " + dir.string() +
                                     " has no manifest (ndrender.json) to prove its 3 frame files "
                                     "are this render's, so every frame is rendered again"});
  // The manifest now written proves the frames rendered from here on: a second resume trusts.
  const ClaimedOutput again = claim_output_folder(scene_, r);
  EXPECT_TRUE(again.resume);
  EXPECT_TRUE(again.warnings.empty());
}

TEST_F(OutputPolicy, ResumeNeedsTheSamePixelScaleAndDpi) {
  OutputRequest r = request("p");
  r.pixel_scale = 2;
  claim_output_folder(scene_, r);
  r.resume = true;
  EXPECT_TRUE(claim_output_folder(scene_, r).resume);
  for (const auto& [scale, dpi, changed] :
       {std::tuple{1.0, 0.0, std::string("the pixel scale (2 → 1)")},
        std::tuple{2.0, 300.0, std::string("the resolution (dpi 0 → 300)")}}) {
    r.pixel_scale = scale;
    r.dpi = dpi;
    try {
      claim_output_folder(scene_, r);
      ADD_FAILURE() << "expected an InputError for " << changed;
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("holds another render: " + changed + " changed"),
                std::string::npos)
          << e.message();
    }
  }
}

TEST_F(OutputPolicy, ResumeRefusesAManifestThatDoesNotRecordThePixelScale) {
  const fs::path dir = root_ / "old";
  claim_output_folder(scene_, request("old"));
  RenderManifest older = *read_manifest(dir);
  older.pixel_scale.reset();  // as versions before it was recorded wrote it
  older.dpi.reset();
  write_manifest(dir, older);
  ASSERT_FALSE(read_manifest(dir)->pixel_scale);
  OutputRequest r = request("old");
  r.resume = true;
  try {
    claim_output_folder(scene_, r);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("the pixel scale (not recorded → 1)"), std::string::npos)
        << e.message();
  }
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
  touch(dir / ".frame_0001.g7h8i9.tmp.exr");  // any frame format
  touch(dir / ".frame_0002.d4e5f6.tmp.png");
  touch(dir / ".v.j1k2l3.tmp.mp4");  // a video's: only with every frame selected
  touch(frame_path(dir, 1, 6, "png"));
  EXPECT_EQ(remove_stale_temporaries(dir, std::vector<int>{0, 1}),
            (std::vector<fs::path>{dir / ".frame_0001.a1b2c3.tmp.png",
                                   dir / ".frame_0001.g7h8i9.tmp.exr"}));
  EXPECT_EQ(names(dir), (std::vector<std::string>{".frame_0002.d4e5f6.tmp.png", ".v.j1k2l3.tmp.mp4",
                                                  "frame_0001.png"}));
}

TEST_F(OutputPolicy, TheTemporariesRuleTakesVideosTemporariesAndOnlyNdrendersNames) {
  const fs::path dir = root_ / "v";
  fs::create_directories(dir);
  const std::vector<std::string> ours{".clip.A1b2C3.tmp.mp4",      ".clip.zzzzzz.tmp.webm",
                                      ".clip.000000.tmp.mov",      ".preview.Aa0Bb1.tmp.gif",
                                      ".frame_0004.123.7.tmp.png", ".my.video.x1y2z3.tmp.mp4"};
  const std::vector<std::string> others{"clip.mp4",
                                        ".clip.A1b2C.tmp.mp4",  // five random characters
                                        ".clip.A1b2C34.tmp.mp4",
                                        ".clip.A1-2C3.tmp.mp4",
                                        "clip.A1b2C3.tmp.mp4",
                                        ".clip.A1b2C3.tmp.avi",
                                        ".clip.A1b2C3.mp4",
                                        ".notes.A1b2C3.tmp.txt"};
  for (const auto& n : ours) touch(dir / n);
  for (const auto& n : others) touch(dir / n);
  std::vector<fs::path> expected;
  for (const auto& n : ours) expected.push_back(dir / n);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(remove_stale_temporaries(dir, std::nullopt), expected);
  std::vector<std::string> left(others);
  std::sort(left.begin(), left.end());
  EXPECT_EQ(names(dir), left);
  // One output's temporaries, by its name (a --video FILE anywhere).
  touch(dir / ".clip.Q1w2E3.tmp.mp4");
  touch(dir / ".clip.Q1w2E3.tmp.webm");
  EXPECT_EQ(remove_temporaries_of(dir / "clip.mp4"),
            std::vector<fs::path>{dir / ".clip.Q1w2E3.tmp.mp4"});
}

TEST_F(OutputPolicy, CoverageOfEveryFrameIsTheWholeAnimation) {
  EXPECT_EQ(coverage_of({0, 1, 2, 3, 4, 5}, 6), std::nullopt);
  EXPECT_EQ(coverage_of({5, 4, 3, 2, 1, 0, 0}, 6), std::nullopt);
  EXPECT_EQ(coverage_of({0, 2, 4}, 6), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(coverage_of({}, 6), std::vector<int>{});  // an empty shard covers nothing
  EXPECT_EQ(coverage_of({0, 1, 2, 3, 4, 6}, 7), (std::vector<int>{0, 1, 2, 3, 4, 6}));
}

}  // namespace
}  // namespace ndr
