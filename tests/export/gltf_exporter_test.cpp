// Tests of the glTF exporter's documented choices: which frames become keys, and which trail dots
// a key shows. The scene-level checks (every scene through the validator and three.js) are the
// ExportGltf.* ctest tests.
#include <gtest/gtest.h>
#include <ndrender/export/gltf_exporter.h>

namespace ndr {
namespace {

TEST(GltfKeyFrames, EveryFrameUnderTheCap) {
  const auto k = gltf_key_frames(0, 59, 128);
  ASSERT_EQ(k.size(), 60u);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(k[i], i);
}

TEST(GltfKeyFrames, SampledEvenlyWithBothEndsOverTheCap) {
  const auto k = gltf_key_frames(10, 1009, 128);  // 1000 frames, 128 keys
  ASSERT_EQ(k.size(), 128u);
  EXPECT_EQ(k.front(), 10);
  EXPECT_EQ(k.back(), 1009);
  for (std::size_t i = 1; i < k.size(); ++i) {
    const int gap = k[i] - k[i - 1];
    // Even spacing: 999/127 ≈ 7.87 frames, so every gap is 7 or 8.
    EXPECT_TRUE(gap == 7 || gap == 8) << i << ": " << gap;
  }
}

TEST(GltfKeyFrames, SingleFrameIsOneKey) {
  EXPECT_EQ(gltf_key_frames(5, 5, 128), std::vector<int>{5});
}

TEST(GltfAxes, ViewerOnPlusZSeesNdrendersPicture) {
  // ndrender's eye is at y_3 = −d looking along +y_3; glTF viewers look along −z: z = −y_3.
  const Eigen::Vector3f g = gltf_from_view3({0.5, -0.25, 2.0});
  EXPECT_EQ(g, Eigen::Vector3f(0.5f, -0.25f, -2.0f));
}

}  // namespace
}  // namespace ndr
