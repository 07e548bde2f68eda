// Tours are reproducible: a scene built twice from the same seed renders byte-identical PNG
// frames (the guided search, the Haar targets and the plane path all run again), on any number of
// threads, and another seed renders other frames.
#include <gtest/gtest.h>
#include <ndrender/render/render_animation.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "scene/scene_text.h"

namespace ndr {
namespace {

namespace fs = std::filesystem;

// The golden guided holes tour's points (tests/golden/guided_holes_6d), climbed from `seed`.
std::string guided(int seed) {
  return R"({"dim": 6, "image": {"width": 96, "height": 72}, "camera": {"projection":
      "orthographic"}, "objects": [{"shape": {"type": "points", "file": "points.csv"},
      "style": {"vertex_radius": 1.5}, "tour": {"type": "guided", "index": "holes",
      "targets": 6, "frames_per_target": 3, "seed": )" +
         std::to_string(seed) + "}}]}";
}

std::string grand(int seed) {
  return R"({"dim": 6, "image": {"width": 96, "height": 72}, "camera": {"projection":
      "orthographic"}, "objects": [{"shape": {"type": "points", "file": "points.csv"},
      "tour": {"type": "grand", "targets": 3, "frames_per_target": 3, "seed": )" +
         std::to_string(seed) + "}}]}";
}

// Builds the scene from its text, renders frames 0 … 6 into a fresh folder on `threads` threads
// and returns every frame file's bytes.
std::vector<std::string> rendered_bytes(const std::string& text, const std::string& name,
                                        int threads) {
  const Scene scene = test::build_scene_text(text, "tests/golden/guided_holes_6d");
  const fs::path dir = fs::temp_directory_path() / ("ndrender_tour_repro_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  RenderOptions options;
  options.output_dir = dir;
  options.threads = threads;
  for (int f = 0; f <= 6; ++f) options.frames.push_back(f);
  render_animation(scene, options);
  std::vector<std::string> bytes;
  for (int f = 0; f <= 6; ++f) {
    char file[32];
    std::snprintf(file, sizeof file, "frame_%04d.png", f);
    std::ifstream in(dir / file, std::ios::binary);
    bytes.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    EXPECT_GT(bytes.back().size(), 100u) << file;
  }
  fs::remove_all(dir);
  return bytes;
}

void expect_reproducible(const std::string& a, const std::string& b, const std::string& other,
                         const std::string& name) {
  const std::vector<std::string> first = rendered_bytes(a, name + "_a", 1);
  const std::vector<std::string> again = rendered_bytes(b, name + "_b", 2);
  const std::vector<std::string> different = rendered_bytes(other, name + "_c", 1);
  for (std::size_t f = 0; f < first.size(); ++f)
    EXPECT_TRUE(first[f] == again[f]) << name << " frame " << f << " differs with the same seed";
  // Frame 0 of another seed starts from another random plane; every later frame differs too.
  for (std::size_t f = 0; f < first.size(); ++f)
    EXPECT_FALSE(first[f] == different[f]) << name << " frame " << f << " is the same";
}

TEST(TourReproducibility, TheSameSeedGivesByteIdenticalFramesAndAnotherSeedDoesNot) {
  expect_reproducible(guided(4), guided(4), guided(5), "guided");
  expect_reproducible(grand(4), grand(4), grand(5), "grand");
}

}  // namespace
}  // namespace ndr
