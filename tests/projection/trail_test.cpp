// The trail-dot rule (Trail::shows, scene.h), and TrailPaths showing exactly the dots it allows.
#include <gtest/gtest.h>
#include <ndrender/projection/trail.h>

#include "render/test_scenes.h"

namespace ndr {
namespace {

TEST(TrailDots, ShownFromTheFirstFrameOrWithinLength) {
  Trail all;  // length 0: every dot up to the current frame
  EXPECT_TRUE(all.shows(0, 0));
  EXPECT_TRUE(all.shows(0, 30));
  EXPECT_FALSE(all.shows(31, 30));
  Trail recent;
  recent.length = 5;  // max(0, f − length) ≤ k ≤ f
  EXPECT_FALSE(recent.shows(24, 30));
  EXPECT_TRUE(recent.shows(25, 30));
  EXPECT_TRUE(recent.shows(30, 30));
}

TEST(TrailDots, OnlyEveryNthFrameHasADot) {
  Trail t;
  t.every = 3;
  t.length = 7;  // frame 20 reaches back to frame 13: dots at 15 and 18
  EXPECT_EQ(t.oldest_shown(20), 15);
  EXPECT_FALSE(t.shows(13, 20));
  EXPECT_FALSE(t.shows(14, 20));
  EXPECT_TRUE(t.shows(15, 20));
  EXPECT_FALSE(t.shows(16, 20));
  EXPECT_TRUE(t.shows(18, 20));
  EXPECT_FALSE(t.shows(21, 20));
}

// most_shown() is the largest count of k with shows(k, f) over every frame f, by brute force,
// over lengths and steps (including lengths longer than the animation).
TEST(TrailDots, MostShownIsTheLargestCountOverTheFrames) {
  for (int frames : {1, 2, 7, 30}) {
    for (int every : {1, 2, 3, 8}) {
      for (int length : {0, 1, 2, 5, 29, 40}) {
        Trail t;
        t.every = every;
        t.length = length;
        int most = 0;
        for (int f = 0; f < frames; ++f) {
          int count = 0;
          for (int k = 0; k < frames; ++k) count += t.shows(k, f);
          most = std::max(most, count);
        }
        EXPECT_EQ(t.most_shown(frames), most) << frames << " " << every << " " << length;
      }
    }
  }
}

// TrailPaths enumerates the dots of exactly the frames shows() allows, oldest first.
TEST(TrailPaths, DrawsTheDotsTheRuleShows) {
  Scene scene = test::empty_scene(2, 200, 20);
  scene.camera.scale = 1.0;
  scene.animation.frame_count = 40;
  SceneObject o = test::point_object(Eigen::Vector2d(0, 0), 0.0f);
  o.motion = PosePath({{0.0, {Eigen::Matrix2d::Identity(), Eigen::Vector2d(-80, 0)}},
                       {39.0, {Eigen::Matrix2d::Identity(), Eigen::Vector2d(76, 0)}}});
  Trail trail;
  trail.vertices = {0};
  trail.every = 3;
  trail.length = 10;
  o.trails = {trail};
  scene.objects.push_back(o);
  const ProjectionChain chain(scene.camera, scene.dim);
  const Framing framing = fit_framing(scene, chain);
  const TrailPaths paths(scene, chain, framing);
  for (int f : {0, 5, 9, 10, 24, 39}) {
    std::vector<double> xs;
    paths.for_each_dot(scene, 0, 0, f, [&](const PixelPoint& p) { xs.push_back(p.x); });
    std::vector<double> expected;
    for (int k = 0; k <= f; ++k) {
      // 4 px a frame from x = 100 − 80 (framing: scale 1, centred on the picture).
      if (trail.shows(k, f)) expected.push_back(100.0 - 80.0 + 4.0 * k);
    }
    ASSERT_EQ(xs.size(), expected.size()) << f;
    for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(xs[i], expected[i], 1e-9) << f;
  }
}

}  // namespace
}  // namespace ndr
