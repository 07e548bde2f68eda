// The POV-Ray cross-check: the same frames drawn by ndrender's rasteriser and ray traced by
// POV-Ray from `export pov` scenes must cover the same pixels.
//
// POV-Ray shares nothing with the rasteriser but the n → 3 part of the projection: it performs
// the last step 3 → 2 with its own camera (matched, pov_camera.h), traces its own cones and
// spheres, and anti-aliases its own way. So agreement checks the last step, the framing, the
// stroke widths, the vertex dots and the trail dots of the rasteriser against an independent
// renderer.
//
// Edge masks: a pixel is ink when some channel, in LINEAR light, differs from the background by
// more than kInkThreshold = 0.3 of full scale (image_masks.h says why linear). For a stroke of
// full contrast that is 30 % coverage; for the faintest strokes here (fade-cued far edges at
// ~45 % opacity) about two thirds — always inside the anti-aliased border, never in the tail.
// Tolerance: intersection over union ≥ kMinIou = 0.8. The strokes are 1.6–2.5 px wide, so about
// half of every mask is border pixels, where the two anti-aliasing filters differ (POV-Ray's
// adaptive supersampling, a box filter in linear light, vs. the rasteriser's coverage profile
// through the viewers' tone, raster/stroke_tone.h, which makes dark borders on a light ground
// fuller): measured IoU 0.83–0.89 (0.93–0.96 with linear borders). Shifting the POV-Ray mask by
// one pixel drops it to 0.53–0.72 (measured on these frames), so a camera or framing error of
// that size cannot pass.
// Images are small (the scenes' size halved) and 3 frames per scene: ~9 povray runs in parallel.
// On failure both masks and both frames stay in the test's output folder.
#include <gtest/gtest.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/export/pov_exporter.h>
#include <ndrender/export/view_3d.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/scene_loader.h>

#include <cstdio>
#include <filesystem>

#include "image_masks.h"

namespace ndr {
namespace {
namespace fs = std::filesystem;

constexpr float kInkThreshold = 0.3f;
constexpr double kMinIou = 0.8;

struct Case {
  std::string scene;  // relative to the source tree
  double image_scale;
};

struct Frame {
  std::string scene_name;
  int frame;
  fs::path raster, pov_png;
};

// Renders frames 0, middle and last of each case with the rasteriser and with POV-Ray (flat look)
// into `folder`, and checks the ink masks (threshold `ink`, linear light) for IoU ≥ min_iou.
void cross_check(const std::vector<Case>& cases, const std::string& folder, float ink,
                 double min_iou) {
  const fs::path out = fs::path(NDRENDER_BINARY_DIR) / "tests" / "export" / "out" / folder;
  fs::remove_all(out);
  fs::create_directories(out);

  std::vector<Scene> scenes;
  scenes.reserve(cases.size());
  std::vector<Frame> frames;
  std::vector<PovrayJob> jobs;
  for (const Case& c : cases) {
    Scene s = load_scene(fs::path(NDRENDER_SOURCE_DIR) / c.scene);
    s.image.width = static_cast<int>(s.image.width * c.image_scale);
    s.image.height = static_cast<int>(s.image.height * c.image_scale);
    scenes.push_back(std::move(s));
    const Scene& scene = scenes.back();
    const fs::path dir = out / scene.name;
    fs::create_directories(dir);

    const FrameRenderer renderer(scene);
    const View3d view(scene);
    FrameWorkspace workspace;
    Framebuffer framebuffer;
    const int last = scene.animation.frame_count - 1;
    for (int f : {0, last / 2, last}) {
      renderer.render(f, workspace, framebuffer);
      Frame fr{scene.name, f, dir / ("raster_" + std::to_string(f) + ".png"),
               dir / ("pov_" + std::to_string(f) + ".png")};
      write_frame(framebuffer, fr.raster, {});
      const fs::path pov = dir / ("pov_" + std::to_string(f) + ".pov");
      write_file_atomically(pov, pov_source(build_pov_frame(view, f, PovLook::kFlat)));
      jobs.push_back({f, pov, fr.pov_png});
      frames.push_back(fr);
    }
  }
  PovrayOptions options;
  // run_povray takes one size: group the jobs by scene.
  std::size_t j = 0;
  for (const Scene& s : scenes) {
    std::vector<PovrayJob> group(jobs.begin() + j, jobs.begin() + j + 3);
    j += 3;
    options.width = s.image.width;
    options.height = s.image.height;
    run_povray(group, options);
  }

  for (const Frame& fr : frames) {
    const test::Image raster = test::to_linear(test::read_image(fr.raster));
    const test::Image pov = test::to_linear(test::read_image(fr.pov_png));
    ASSERT_EQ(raster.width, pov.width);
    ASSERT_EQ(raster.height, pov.height);
    const Eigen::Vector3f bg =
        test::corner_colour(raster);  // the fit keeps a margin: corners are background
    const test::Mask a = test::ink_mask(raster, bg, ink);
    const test::Mask b = test::ink_mask(pov, bg, ink);
    const double iou = test::intersection_over_union(a, b);
    std::printf(
        "[crosscheck] %s frame %d: %dx%d, ink %zu px (raster) vs %zu px (POV-Ray), IoU %.3f\n",
        fr.scene_name.c_str(), fr.frame, raster.width, raster.height, a.count(), b.count(), iou);
    EXPECT_GT(a.count(), 50u) << "the frame should show the object";
    EXPECT_GE(iou, min_iou) << fr.scene_name << " frame " << fr.frame << ": masks in "
                            << fr.raster.parent_path();
    if (iou < min_iou || std::getenv("NDRENDER_KEEP_MASKS")) {
      test::write_mask(
          a, fr.raster.parent_path() / ("mask_raster_" + std::to_string(fr.frame) + ".png"));
      test::write_mask(b,
                       fr.raster.parent_path() / ("mask_pov_" + std::to_string(fr.frame) + ".png"));
    }
  }
}

TEST(PovCrossCheck, RasteriserAndPovrayDrawTheSameEdges) {
  cross_check({{"scenes/paper_fig1.json", 0.25},
               {"tests/export/scenes/crosscheck_5cube_hue.json", 0.75},
               {"tests/export/scenes/crosscheck_gaussian_ortho.json", 0.75}},
              "crosscheck", kInkThreshold, kMinIou);
}

// Face masks: a 4-cube drawn by its translucent faces alone (no edges, no dots), so the ink is the
// faces' silhouette. A pixel is face ink when some channel differs from the background by more
// than kFaceInkThreshold = 0.1 in linear light: one layer of the scene's faces (opacity 0.35, blue
// channel 1) differs by ~0.35, so the cut lies at ~30 % coverage, inside both renderers'
// anti-aliased border. Tolerance IoU ≥ kMinFaceIou = 0.85; measured 0.996–0.998. (A
// threshold between the numbers of layers does not give a finer mask here: every pixel inside the
// 4-cube's outline is covered by several of its 24 squares, so such masks are the outline again.)
constexpr float kFaceInkThreshold = 0.1f;
constexpr double kMinFaceIou = 0.85;

TEST(PovCrossCheck, RasteriserAndPovrayDrawTheSameFaces) {
  cross_check({{"tests/export/scenes/crosscheck_faces_4cube.json", 0.75}}, "crosscheck_faces",
              kFaceInkThreshold, kMinFaceIou);
}

}  // namespace
}  // namespace ndr
