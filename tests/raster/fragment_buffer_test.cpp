// The A-buffer (raster/fragment_buffer.h) resolves a band the same way whether its fragments are
// dense (a counting sort over the band's pixels) or sparse (fewer than one in eight pixels: a sort
// of the fragments by pixel): the same fragments in a small band and in a large one give the same
// pixels, bit for bit, with the depth plane.
#include <gtest/gtest.h>
#include <ndrender/raster/fragment_buffer.h>
#include <ndrender/raster/framebuffer.h>

#include <cstdio>
#include <cstring>
#include <random>

namespace ndr {
namespace {

struct Added {
  int x, y;
  float r, g, b, a, depth;
  std::uint32_t order;
  float bias;
};

// 600 fragments in the 24 × 24 pixels at the origin: up to a few dozen a pixel, equal depths and
// orders among them (the tie rules), strokes' key biases.
std::vector<Added> random_fragments(unsigned seed) {
  std::printf("seed %u\n", seed);
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> coordinate(0, 23), order(0, 5);
  std::uniform_real_distribution<float> channel(0.0f, 1.0f);
  std::uniform_int_distribution<int> depth(0, 7);  // few values: many equal keys
  std::vector<Added> all;
  for (int i = 0; i < 600; ++i) {
    const float a = channel(random);
    all.push_back({coordinate(random), coordinate(random), a * channel(random), a * channel(random),
                   a * channel(random), a, 0.5f * float(depth(random)),
                   static_cast<std::uint32_t>(order(random)), i % 3 == 0 ? 0.25f : 0.0f});
  }
  return all;
}

void resolve_into(const PixelRect& band, const std::vector<Added>& fragments, Framebuffer& fb) {
  FragmentBuffer buffer;
  buffer.begin(band);
  for (const Added& f : fragments) {
    buffer.set_source(f.order, f.bias);
    buffer.add(f.x, f.y, f.r, f.g, f.b, f.a, f.depth);
  }
  buffer.resolve(fb);
}

TEST(FragmentBuffer, SparseAndDenseBandsGiveTheSameBits) {
  for (const unsigned seed : {1u, 2u, 20261225u}) {
    const std::vector<Added> fragments = random_fragments(seed);
    const Rgba background{0.1f, 0.2f, 0.3f, 0.8f};
    Framebuffer dense(256, 256, true, background), sparse(256, 256, true, background);
    resolve_into({0, 0, 24, 24}, fragments, dense);     // 600 fragments, 576 pixels
    resolve_into({0, 0, 256, 256}, fragments, sparse);  // 600 fragments, 65 536 pixels
    int differing = 0;
    for (int y = 0; y < 256; ++y) {
      differing += std::memcmp(dense.pixel(0, y), sparse.pixel(0, y), 256 * 4 * sizeof(float)) != 0;
      differing += std::memcmp(dense.depth_row(y), sparse.depth_row(y), 256 * sizeof(float)) != 0;
    }
    EXPECT_EQ(differing, 0) << "seed " << seed;
    // Something was drawn: the background is gone at the origin's pixels.
    EXPECT_NE(std::memcmp(dense.pixel(3, 3), &background, sizeof background), 0);
  }
}

}  // namespace
}  // namespace ndr
