// Tests of GltfWriter on synthetic data: the structural rules the Khronos validator enforces
// (ecosystem notes §2.2, §6.7) are checked here on the tinygltf model, so a regression names the
// rule; the validator itself runs on the written files in ExportGltfFixtureChecks.
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/export/gltf_writer.h>
#include <tiny_gltf.h>

#include <filesystem>
#include <fstream>

#include "../core/file_size_limit.h"

namespace ndr {
namespace {
namespace fs = std::filesystem;

// K keys of a 3-vertex triangle outline translated by k along x; colours fade with k.
LineAnimation triangle_animation(int keys, bool animate_colour = true) {
  LineAnimation a;
  LineMesh m;
  m.name = "triangle";
  m.positions.resize(1);
  m.colors.resize(1);
  for (int k = 0; k < keys; ++k) {
    a.key_times.push_back(k / 10.0);
    a.key_frames.push_back(k);
    Eigen::Matrix3Xf p(3, 3);
    p << 0, 1, 0,  //
        0, 0, 1,   //
        0, 0, 0;
    p.row(0).array() += float(k);
    m.positions[0].keys.push_back(p);
    if (animate_colour || k == 0) {
      m.colors[0].keys.push_back(Eigen::Matrix4Xf::Constant(4, 3, 1.0f - 0.1f * k));
    }
  }
  m.primitives = {{"edges", LineMode::kLines, 0, 0, {0, 1, 1, 2, 2, 0}},
                  {"vertices", LineMode::kPoints, 0, 0, {}}};
  a.meshes = {m};
  a.extras = {{"n", 4}, {"source", "triangle.json"}, {"fps", 10.0}};
  return a;
}

fs::path temp_dir() {
  const fs::path d = fs::path(NDRENDER_BINARY_DIR) / "tests" / "export" / "out" / "unit";
  fs::create_directories(d);
  return d;
}

TEST(GltfWriter, SetsModeOnEveryPrimitive) {
  tinygltf::Model m;
  build_gltf_model(triangle_animation(3), m);
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.meshes[0].primitives.size(), 2u);
  EXPECT_EQ(m.meshes[0].primitives[0].mode, TINYGLTF_MODE_LINE);
  EXPECT_EQ(m.meshes[0].primitives[1].mode, TINYGLTF_MODE_POINTS);
}

TEST(GltfWriter, BoundsOnEveryPositionAccessorIncludingTargets) {
  tinygltf::Model m;
  build_gltf_model(triangle_animation(4), m);
  int checked = 0;
  for (const auto& p : m.meshes[0].primitives) {
    const auto& base = m.accessors[p.attributes.at("POSITION")];
    EXPECT_EQ(base.minValues.size(), 3u);
    EXPECT_EQ(base.maxValues.size(), 3u);
    ASSERT_EQ(p.targets.size(), 3u);
    for (std::size_t j = 0; j < p.targets.size(); ++j) {
      const auto& t = m.accessors[p.targets[j].at("POSITION")];
      ASSERT_EQ(t.minValues.size(), 3u);
      // Target j is key j+1 minus key 0: a pure shift of j+1 along x.
      EXPECT_DOUBLE_EQ(t.minValues[0], double(j + 1));
      EXPECT_DOUBLE_EQ(t.maxValues[0], double(j + 1));
      EXPECT_DOUBLE_EQ(t.maxValues[1], 0.0);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
}

TEST(GltfWriter, WeightsOutputIsKeysTimesTargetsAndOneHot) {
  tinygltf::Model m;
  build_gltf_model(triangle_animation(5), m);
  ASSERT_EQ(m.animations.size(), 1u);
  const auto& s = m.animations[0].samplers[0];
  EXPECT_EQ(s.interpolation, "LINEAR");
  const auto& in = m.accessors[s.input];
  const auto& out = m.accessors[s.output];
  EXPECT_EQ(in.count, 5u);
  ASSERT_EQ(in.minValues.size(), 1u);
  ASSERT_EQ(in.maxValues.size(), 1u);
  EXPECT_FLOAT_EQ(float(in.maxValues[0]), 0.4f);
  EXPECT_EQ(out.count, 5u * 4u);
  EXPECT_EQ(m.animations[0].channels[0].target_path, "weights");
  // Read the weights back from the buffer: key k is e_{k-1}, key 0 all zeros.
  const auto& v = m.bufferViews[out.bufferView];
  const float* w = reinterpret_cast<const float*>(m.buffers[0].data.data() + v.byteOffset);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 4; ++j)
      EXPECT_EQ(w[k * 4 + j], (k >= 1 && j == k - 1) ? 1.0f : 0.0f) << k << "," << j;
  // Animation views have no target (34962/34963 are for vertex/index data only).
  EXPECT_EQ(v.target, 0);
}

TEST(GltfWriter, ColourTargetsOnlyWhenTheColourChanges) {
  tinygltf::Model animated, fixed;
  build_gltf_model(triangle_animation(3, true), animated);
  build_gltf_model(triangle_animation(3, false), fixed);
  EXPECT_EQ(animated.meshes[0].primitives[0].targets[0].count("COLOR_0"), 1u);
  EXPECT_EQ(fixed.meshes[0].primitives[0].targets[0].count("COLOR_0"), 0u);
}

TEST(GltfWriter, UsesUnlitExtensionAndCopiesExtras) {
  tinygltf::Model m;
  build_gltf_model(triangle_animation(2), m);
  ASSERT_EQ(m.extensionsUsed.size(), 1u);
  EXPECT_EQ(m.extensionsUsed[0], "KHR_materials_unlit");
  ASSERT_FALSE(m.materials.empty());
  EXPECT_EQ(m.materials[0].extensions.count("KHR_materials_unlit"), 1u);
  ASSERT_TRUE(m.scenes[0].extras.Has("n"));
  EXPECT_EQ(m.scenes[0].extras.Get("n").Get<int>(), 4);
  EXPECT_EQ(m.scenes[0].extras.Get("source").Get<std::string>(), "triangle.json");
}

TEST(GltfWriter, SingleKeyHasNoTargetsAndNoAnimation) {
  tinygltf::Model m;
  build_gltf_model(triangle_animation(1), m);
  EXPECT_TRUE(m.animations.empty());
  EXPECT_TRUE(m.meshes[0].primitives[0].targets.empty());
  EXPECT_TRUE(m.meshes[0].weights.empty());
}

TEST(GltfWriter, BufferSizeEstimateMatchesTheModel) {
  const auto a = triangle_animation(6);
  tinygltf::Model m;
  build_gltf_model(a, m);
  // The estimate leaves out only the padding to 4-byte alignment, which float data never needs.
  EXPECT_EQ(gltf_buffer_bytes(a), m.buffers[0].data.size());
}

TEST(GltfWriter, RoundTripsThroughTinyGltfReader) {
  const fs::path dir = temp_dir();
  for (const char* name : {"roundtrip.glb", "roundtrip.gltf"}) {
    const fs::path p = dir / name;
    write_gltf(triangle_animation(4), p);
    tinygltf::TinyGLTF io;
    tinygltf::Model m;
    std::string err, warn;
    const bool ok = p.extension() == ".glb" ? io.LoadBinaryFromFile(&m, &err, &warn, p.string())
                                            : io.LoadASCIIFromFile(&m, &err, &warn, p.string());
    ASSERT_TRUE(ok) << err;
    EXPECT_TRUE(warn.empty()) << warn;
    EXPECT_EQ(m.meshes[0].primitives[0].targets.size(), 3u);
    EXPECT_EQ(m.animations.size(), 1u);
  }
  // No temporary file is left behind.
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().extension().string().find("tmp"), std::string::npos) << e.path();
}

TEST(GltfWriter, RejectsUnknownExtension) {
  EXPECT_THROW(write_gltf(triangle_animation(2), temp_dir() / "x.obj"), InputError);
}

TEST(GltfWriter, RejectsMissingFolder) {
  EXPECT_THROW(write_gltf(triangle_animation(2), temp_dir() / "no" / "such" / "x.glb"),
               OutputError);
}

TEST(GltfWriter, RejectsKeyCountMismatch) {
  auto a = triangle_animation(3);
  a.meshes[0].positions[0].keys.pop_back();
  tinygltf::Model m;
  EXPECT_THROW(build_gltf_model(a, m), InputError);
}

TEST(GltfWriter, RejectsIndexPastTheVertices) {
  auto a = triangle_animation(2);
  a.meshes[0].primitives[0].indices.back() = 3;
  tinygltf::Model m;
  EXPECT_THROW(build_gltf_model(a, m), InputError);
}

TEST(GltfWriter, NamesAreDataInTheJson) {
  // Quotes, backslashes, newlines, terminal escapes and bytes that are not UTF-8 in every string
  // that reaches the file: the file stays valid JSON (nlohmann would throw on the bytes), and each
  // name reads back as printable() of what was given.
  const std::string hostile = "a\"b\\c\nd\x1b[31m</script>\xff\xfe";
  LineAnimation a = triangle_animation(2);
  a.meshes[0].name = hostile;
  a.meshes[0].primitives[0].name = hostile;
  a.animation_name = hostile;
  a.extras = {{"source", hostile}, {"scene", hostile}};
  const fs::path p = temp_dir() / "names.gltf";
  write_gltf(a, p);
  tinygltf::TinyGLTF io;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(io.LoadASCIIFromFile(&m, &err, &warn, p.string())) << err;
  const std::string expected = printable(hostile, 1000);
  EXPECT_EQ(m.nodes[0].name, expected);
  EXPECT_EQ(m.meshes[0].name, expected);
  EXPECT_EQ(m.animations[0].name, expected);
  EXPECT_EQ(m.scenes[0].extras.Get("source").Get<std::string>(), expected);
  EXPECT_EQ(m.meshes[0].primitives[0].extras.Get("name").Get<std::string>(), expected);
}

TEST(GltfWriter, FailedWriteIsAnOutputErrorAndLeavesNoFile) {
  const fs::path dir = temp_dir() / "write_fails";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name : {"x.glb", "x.gltf"}) {
    try {
      const test::FileSizeLimit limit(512);
      write_gltf(triangle_animation(8), dir / name);
      ADD_FAILURE() << "no error writing " << name;
    } catch (const OutputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind((dir / name).string() + ": write failed: ", 0), 0u)
          << e.what();
    }
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace ndr
