// Golden-image tests: every folder tests/golden/<case>/ holds a scene (scene.json) and its
// reference frames (reference/frame_NNNN.png). The test renders exactly those frames and compares
// them with compare/scene_comparison.h — the code and default tolerances of `ndrender compare`
// (compare/image_compare.h states and justifies them: a channel may differ by 2/255, and at most
// 0.05 % of a frame's pixels may).
//
// On failure the rendered frames stay in <build>/test_output/golden/<case>/actual/ and
// |actual − reference| × 8 in <build>/test_output/golden/<case>/diff/ (the test prints the paths).
//
// Regenerate the references (after a deliberate change of the picture; look at them before
// committing):
//     tests/golden/regenerate.sh            (builds, then runs the command below)
//     NDRENDER_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden
// With NDRENDER_UPDATE_GOLDEN set, each case renders every frame of its scene into its
// reference/ folder (replacing the old frames) and passes.
#include <gtest/gtest.h>
#include <ndrender/compare/frame_comparison.h>
#include <ndrender/compare/scene_comparison.h>
#include <ndrender/core/simd.h>
#include <ndrender/render/render_animation.h>
#include <ndrender/scene/scene_loader.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;

fs::path golden_root() { return fs::path(NDRENDER_SOURCE_DIR) / "tests" / "golden"; }

std::vector<std::string> golden_cases() {
  std::vector<std::string> cases;
  for (const auto& entry : fs::directory_iterator(golden_root())) {
    if (entry.is_directory() && fs::exists(entry.path() / "scene.json"))
      cases.push_back(entry.path().filename().string());
  }
  std::sort(cases.begin(), cases.end());
  return cases;
}

// "tesseract_trail" → "TesseractTrail" (GoogleTest names carry no underscores here).
std::string pascal_case(const std::string& name) {
  std::string out;
  bool upper = true;
  for (char c : name) {
    if (c == '_' || c == '-') {
      upper = true;
    } else {
      out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
      upper = false;
    }
  }
  return out;
}

class GoldenTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenTest, MatchesReference) {
  const fs::path dir = golden_root() / GetParam();
  const Scene scene = load_scene(dir / "scene.json");
  const fs::path reference = dir / "reference";

  if (std::getenv("NDRENDER_UPDATE_GOLDEN")) {
    fs::create_directories(reference);
    for (const fs::path& old : list_frame_files(reference)) fs::remove(old);
    RenderOptions options;
    options.output_dir = reference;
    for (int f = 0; f < scene.animation.frame_count; ++f) options.frames.push_back(f);
    render_animation(scene, options);
    std::printf("updated %d reference frames in %s\n", scene.animation.frame_count,
                reference.c_str());
    return;
  }

  const fs::path out = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "golden" / GetParam();
  const fs::path actual = out / "actual", diff = out / "diff";
  fs::remove_all(out);
  fs::create_directories(actual);
  const std::vector<FrameComparison> results =
      compare_scene_with_references(scene, reference, actual, {}, diff);
  ASSERT_FALSE(results.empty()) << reference << " holds no reference frames";
  for (const FrameComparison& c : results) {
    EXPECT_TRUE(c.passed())
        << c.line() << "\n  actual: " << c.actual << "\n  reference: " << c.reference
        << "\n  regenerate (after looking at the frames): tests/golden/regenerate.sh";
  }
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenTest, ::testing::ValuesIn(golden_cases()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return pascal_case(info.param);
                         });

}  // namespace
}  // namespace ndr

// The goldens run twice in the test command: with the kernels this CPU has, and with
// NDRENDER_SIMD=portable (tests/render/CMakeLists.txt), where every kernel must be the portable
// one — the pictures a machine without SSE2 or AVX2 draws.
TEST(GoldenKernels, RunWithTheKernelsTheEnvironmentAsksFor) {
  const char* cap = std::getenv("NDRENDER_SIMD");
  std::printf("kernels: %s\n", std::string(ndr::simd_level_name(ndr::simd_level())).c_str());
  if (cap && std::string(cap) == "portable")
    EXPECT_EQ(ndr::simd_level(), ndr::SimdLevel::kPortable);
}
