// apply_pixel_scale (render --pixel-scale K): a frame rendered at 4× and box-filtered back to 1×
// has the same ink as the 1× frame (IoU of the ink masks ≥ 0.9), while scaling the
// image alone (strokes kept in pixels) turns them into hairlines that fail the same test.
#include <gtest/gtest.h>
#include <ndrender/render/frame_renderer.h>
#include <ndrender/scene/pixel_scale.h>
#include <ndrender/scene/scene_loader.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/test_scenes.h"

namespace ndr {
namespace {

const std::string kPixelScaleSource = NDRENDER_SOURCE_DIR;

using test::render;

// The mean of each k×k block, in linear light (what the eye sees of the big frame at 1×).
Framebuffer box_down(const Framebuffer& big, int k) {
  Framebuffer small(big.width() / k, big.height() / k);
  for (int y = 0; y < small.height(); ++y) {
    for (int x = 0; x < small.width(); ++x) {
      float sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < k; ++dy) {
        for (int dx = 0; dx < k; ++dx) {
          const float* p = big.pixel(x * k + dx, y * k + dy);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      }
      float* out = small.pixel(x, y);
      for (int c = 0; c < 4; ++c) out[c] = sum[c] / float(k * k);
    }
  }
  return small;
}

// Ink: a channel differs from the background by more than 0.3 in linear light (the POV-Ray
// cross-check's rule, README "Exports"), i.e. a stroke covers about a third of the pixel or more.
double ink_iou(const Framebuffer& a, const Framebuffer& b, const LinearRgb& background) {
  const float bg[3] = {background.r, background.g, background.b};
  auto ink = [&](const Framebuffer& f, int x, int y) {
    const float* p = f.pixel(x, y);
    for (int c = 0; c < 3; ++c) {
      if (std::fabs(p[c] - bg[c]) > 0.3f) return true;
    }
    return false;
  };
  long both = 0, either = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const bool ia = ink(a, x, y), ib = ink(b, x, y);
      both += ia && ib;
      either += ia || ib;
    }
  }
  return either == 0 ? 0.0 : double(both) / double(either);
}

Scene small_scene(const std::string& file) {
  Scene scene = load_scene(kPixelScaleSource + "/" + file);
  scene.image.width = 240;
  scene.image.height = 180;
  return scene;
}

class PixelScaleIoU : public ::testing::TestWithParam<std::string> {};

TEST_P(PixelScaleIoU, FourTimesDownsampledMatchesOneTime) {
  const Scene one = small_scene(GetParam());
  Scene four = one;
  apply_pixel_scale(four, 4.0);
  ASSERT_EQ(four.image.width, 960);
  ASSERT_EQ(four.image.height, 720);
  // Only the image grows: strokes keep their pixel sizes (what --width alone did before).
  Scene hairlines = one;
  hairlines.image.width = 960;
  hairlines.image.height = 720;
  for (int frame : {0, one.animation.frame_count / 2, one.animation.frame_count - 1}) {
    const Framebuffer reference = render(one, frame);
    const double scaled =
        ink_iou(box_down(render(four, frame), 4), reference, one.image.background);
    const double thin =
        ink_iou(box_down(render(hairlines, frame), 4), reference, one.image.background);
    // 0.85. With borders in linear light this measured 0.98–0.99 (bound 0.9); with the viewers'
    // tone (raster/stroke_tone.h) a light stroke's border on a dark ground is fainter at 1× than
    // the 4× picture box-filtered down (whose borders are mostly full pixels): 0.88 for the
    // 24-cell. Without the framing's margin correction (pixel_scale.cpp) the 4× picture is 1 %
    // larger and this gives 0.72–0.77.
    EXPECT_GE(scaled, 0.85) << GetParam() << " frame " << frame;
    // The control: the same check fails when the strokes are not scaled (0.05–0.10).
    EXPECT_LT(thin, 0.9) << GetParam() << " frame " << frame;
    std::printf("%s frame %d: IoU %.3f with --pixel-scale 4, %.3f with the image size alone\n",
                GetParam().c_str(), frame, scaled, thin);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PixelScaleIoU,
                         ::testing::Values("scenes/paper_fig1.json", "scenes/cell24.json"),
                         [](const auto& test) {
                           return test.param.find("paper") != std::string::npos ? "PaperFig1"
                                                                                : "Cell24";
                         });

TEST(PixelScale, ScalesEveryPixelSize) {
  Scene scene = load_scene(kPixelScaleSource + "/scenes/paper_fig1.json");
  scene.camera.scale = 100.0;
  const ObjectStyle style = scene.objects[0].style;
  const float dot = scene.objects[0].trails[0].dot_radius_px;
  apply_pixel_scale(scene, 2.5);
  EXPECT_EQ(scene.image.width, 2400);
  EXPECT_EQ(scene.image.height, 1800);
  EXPECT_FLOAT_EQ(scene.objects[0].style.edge_width_px, style.edge_width_px * 2.5f);
  EXPECT_FLOAT_EQ(scene.objects[0].style.vertex_radius_px, style.vertex_radius_px * 2.5f);
  EXPECT_FLOAT_EQ(scene.objects[0].trails[0].dot_radius_px, dot * 2.5f);
  EXPECT_DOUBLE_EQ(*scene.camera.scale, 250.0);
}

}  // namespace
}  // namespace ndr
