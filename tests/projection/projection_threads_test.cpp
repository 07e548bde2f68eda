// The projection's parallel loops (mesh_projection.h's project_vertex_blocks, used by the
// framing's fit, FrameGeometry::compute and the eye clearance check): the same results, bit for
// bit, on one thread and on several. A 15-cube has 32 blocks of 1 024 vertices, past the 16 from
// which the loops start a second thread; the turn makes every block's bounds different.
#include <gtest/gtest.h>
#include <ndrender/projection/eye_clearance.h>
#include <ndrender/projection/frame_geometry.h>
#include <ndrender/projection/framing.h>
#include <ndrender/projection/mesh_projection.h>

#include "render/test_scenes.h"

namespace ndr {
namespace {

Scene turning_15_cube() {
  Scene scene = test::empty_scene(15, 320, 240);
  scene.animation.frame_count = 3;
  scene.objects.push_back(test::turning_hypercube(15, 3, 0.7));
  return scene;
}

TEST(ProjectionThreads, BlocksCoverEveryVertexOnce) {
  const Scene scene = turning_15_cube();
  const Eigen::MatrixXd& v = scene.objects[0].mesh.vertices;
  ASSERT_GE(projection_blocks(v.cols()), static_cast<std::size_t>(kParallelProjectionBlocks));
  const ProjectionChain chain(scene.camera, scene.dim);
  const AffineMap map = view_from_object(scene, scene.objects[0], 1.0);
  std::vector<int> seen(static_cast<std::size_t>(v.cols()), 0);
  std::vector<std::optional<ProjectedPoint>> one(seen.size());
  project_vertices(chain, map, v, [&](Eigen::Index j, const std::optional<ProjectedPoint>& p) {
    one[static_cast<std::size_t>(j)] = p;
  });
  project_vertex_blocks(chain, map, v, 2,
                        [&](std::size_t b, Eigen::Index j, const std::optional<ProjectedPoint>& p) {
                          EXPECT_EQ(b, static_cast<std::size_t>(j / kProjectionBlock));
                          ++seen[static_cast<std::size_t>(j)];  // each index on one thread
                          const auto& q = one[static_cast<std::size_t>(j)];
                          ASSERT_EQ(p.has_value(), q.has_value());
                          if (p) {
                            EXPECT_EQ(p->image.x(), q->image.x());  // the serial loop's, exactly
                            EXPECT_EQ(p->image.y(), q->image.y());
                            EXPECT_EQ(p->depth, q->depth);
                          }
                        });
  for (std::size_t j = 0; j < seen.size(); ++j) ASSERT_EQ(seen[j], 1) << j;
}

TEST(ProjectionThreads, FramingAndGeometryDoNotDependOnThreads) {
  const Scene scene = turning_15_cube();
  const ProjectionChain chain(scene.camera, scene.dim);
  FramingOptions one_thread, two_threads;
  one_thread.threads = 1;
  two_threads.threads = 2;
  const Framing a = fit_framing(scene, chain, one_thread);
  const Framing b = fit_framing(scene, chain, two_threads);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.centre.x(), b.centre.x());
  EXPECT_EQ(a.centre.y(), b.centre.y());
  EXPECT_EQ(a.depth_near, b.depth_near);
  EXPECT_EQ(a.depth_far, b.depth_far);
  EXPECT_LT(a.depth_near, a.depth_far);  // a real range, so the comparison means something

  FrameGeometry g1, g2;
  g1.compute(scene, chain, a, 1.0, 1);
  g2.compute(scene, chain, a, 1.0, 2);
  const auto v1 = g1.vertices(0), v2 = g2.vertices(0);
  ASSERT_EQ(v1.size(), v2.size());
  for (std::size_t j = 0; j < v1.size(); ++j) {
    ASSERT_EQ(v1[j].visible, v2[j].visible) << j;
    ASSERT_TRUE(v1[j].point.x == v2[j].point.x && v1[j].point.y == v2[j].point.y &&
                v1[j].point.depth == v2[j].point.depth)
        << j;
  }
}

TEST(ProjectionThreads, EyeClearanceDoesNotDependOnThreads) {
  // Eyes at distance 1.26 from a 15-cube of circumradius 1, turning: frames 2 … 7 put vertices
  // behind an eye (w ≤ near; found by trying distances), frames 0, 1 and 8 do not.
  Scene scene = turning_15_cube();
  scene.animation.frame_count = 9;
  scene.objects[0] = test::turning_hypercube(15, 9, 1.4);
  scene.camera.steps.assign(13, ProjectionStep{1.0, 1.26});
  const std::vector<int> frames{0, 1, 2, 3, 4, 5, 6, 7, 8};
  const EyeClearance one = check_eye_clearance(scene, frames, 1);
  const EyeClearance two = check_eye_clearance(scene, frames, 2);
  ASSERT_EQ(one.problems.size(), two.problems.size());
  ASSERT_EQ(one.problems.size(), 1u);            // the scene does exercise the early stop …
  ASSERT_EQ(one.problems[0].frames.size(), 1u);  // … and stops for some frames only
  EXPECT_EQ(one.problems[0].frames[0].first, 2);
  EXPECT_EQ(one.problems[0].frames[0].last, 7);
  ASSERT_EQ(one.problems[0].frames.size(), two.problems[0].frames.size());
  for (std::size_t i = 0; i < one.problems[0].frames.size(); ++i) {
    EXPECT_EQ(one.problems[0].frames[i].first, two.problems[0].frames[i].first);
    EXPECT_EQ(one.problems[0].frames[i].last, two.problems[0].frames[i].last);
  }
}

}  // namespace
}  // namespace ndr
