// render_animation: frames on disk, the same for any thread count, --resume, cancellation.
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/render/render_animation.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "test_scenes.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

fs::path render_animation_scratch(const std::string& name) {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "render_animation" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string animation_file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Scene small_animation() {
  Scene scene = test::empty_scene(4, 96, 64);
  scene.animation.frame_count = 6;
  scene.objects.push_back(test::turning_hypercube(4, 6, 1.2));
  Trail trail;
  trail.vertices = {0};
  trail.color = {1, 0.2f, 0.2f};
  scene.objects[0].trails = {trail};
  return scene;
}

RenderOptions options_for(const fs::path& dir, std::vector<int> frames, int threads) {
  RenderOptions o;
  o.output_dir = dir;
  o.frames = std::move(frames);
  o.threads = threads;
  return o;
}

TEST(RenderAnimation, OutputDoesNotDependOnThreadsOrSharding) {
  const Scene scene = small_animation();
  const fs::path one = render_animation_scratch("one"), two = render_animation_scratch("two"),
                 shards = render_animation_scratch("shards");
  render_animation(scene, options_for(one, {0, 1, 2, 3, 4, 5}, 1));
  render_animation(scene, options_for(two, {0, 1, 2, 3, 4, 5}, 2));
  // Two shards of three frames each, rendered separately: the framing is the whole animation's.
  render_animation(scene, options_for(shards, select_frames(6, std::nullopt, Shard{0, 2}), 1));
  render_animation(scene, options_for(shards, select_frames(6, std::nullopt, Shard{1, 2}), 1));
  for (int f = 0; f < 6; ++f) {
    const std::string name = frame_path("", f, 6, "png").string();
    const std::string reference = animation_file_bytes(one / name);
    ASSERT_FALSE(reference.empty()) << name;
    EXPECT_EQ(reference, animation_file_bytes(two / name)) << name;
    EXPECT_EQ(reference, animation_file_bytes(shards / name)) << name;
  }
  // Frames differ from each other (the cube turns).
  EXPECT_NE(animation_file_bytes(one / "frame_0000.png"),
            animation_file_bytes(one / "frame_0005.png"));
}

TEST(RenderAnimation, ResumeSkipsCompleteFramesAndRedoesBrokenOnes) {
  const Scene scene = small_animation();
  const fs::path dir = render_animation_scratch("resume");
  RenderOptions o = options_for(dir, {0, 1, 2, 3}, 2);
  EXPECT_EQ(render_animation(scene, o).rendered, 4);
  // Frame 2 is broken (not an image), frame 3 removed.
  { std::ofstream(dir / "frame_0002.png") << "not a png"; }
  fs::remove(dir / "frame_0003.png");
  o.resume = true;
  EXPECT_EQ(frames_to_render(scene, o), (std::vector<int>{2, 3}));
  const RenderSummary s = render_animation(scene, o);
  EXPECT_EQ(s.rendered, 2);
  EXPECT_EQ(s.skipped, 2);
  EXPECT_FALSE(s.cancelled);
  EXPECT_TRUE(frames_to_render(scene, o).empty());
}

TEST(RenderAnimation, CancelledBeforeTheStartRendersNothing) {
  const Scene scene = small_animation();
  const fs::path dir = render_animation_scratch("cancel");
  std::atomic<bool> cancel{true};
  RenderOptions o = options_for(dir, {0, 1, 2}, 2);
  o.cancel = &cancel;
  const RenderSummary s = render_animation(scene, o);
  EXPECT_TRUE(s.cancelled);
  EXPECT_EQ(s.rendered, 0);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(RenderAnimation, CancelledMidwayKeepsWhatWasWrittenAndLeavesNoTemporaries) {
  const Scene scene = small_animation();
  const fs::path dir = render_animation_scratch("cancel_midway");
  std::atomic<bool> cancel{false};
  RenderOptions o = options_for(dir, {0, 1, 2, 3, 4, 5}, 1);
  o.cancel = &cancel;
  o.on_progress = [&](const RenderProgress& p) {
    if (p.rendered == 2) cancel = true;  // as a SIGINT after the second frame would
  };
  const RenderSummary s = render_animation(scene, o);
  EXPECT_TRUE(s.cancelled);
  EXPECT_EQ(s.rendered, 2);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary left: " << e.path();
  }
  EXPECT_EQ(files, 2);
}

TEST(RenderAnimation, UnwritableFolderIsAnOutputError) {
  const Scene scene = small_animation();
  EXPECT_THROW(render_animation(scene, options_for("/dev/null/out", {0}, 1)), OutputError);
}

// Threads beyond the frames draw tiles; frames in flight are bounded by the memory model: 8192²
// frames (1 GiB each) with 8 threads are drawn one at a time, on 8 threads each.
TEST(RenderAnimation, ThreadsSplitBetweenFramesAndTilesWithinTheMemoryLimit) {
  Scene scene = small_animation();
  RenderOptions o = options_for("", {0, 1, 2, 3, 4, 5}, 8);
  RenderThreads t = plan_render_threads(scene, o);
  EXPECT_EQ(t.wanted, 6);
  EXPECT_EQ(t.frames_in_flight, 6);
  EXPECT_EQ(t.tile_threads, 1);
  o.frames = {2, 3};
  t = plan_render_threads(scene, o);
  EXPECT_EQ(t.frames_in_flight, 2);
  EXPECT_EQ(t.tile_threads, 4);
  scene.image.width = scene.image.height = 8192;
  o.frames = {0, 1, 2, 3, 4, 5};
  t = plan_render_threads(scene, o);
  EXPECT_EQ(t.wanted, 6);
  EXPECT_EQ(t.frames_in_flight, 1);
  EXPECT_EQ(t.tile_threads, 8);
  EXPECT_GT(t.frame_bytes, 8192.0 * 8192 * 16);
}

TEST(RenderAnimation, ExrFramesCarryDepth) {
  const Scene scene = small_animation();
  const fs::path dir = render_animation_scratch("exr");
  RenderOptions o = options_for(dir, {1}, 1);
  o.format = ImageFormat::kExr;
  render_animation(scene, o);
  EXPECT_TRUE(frame_is_complete(dir / "frame_0001.exr", {96, 64}));
}

}  // namespace
}  // namespace ndr
