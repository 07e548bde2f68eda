// VectorFrameWriter: the SVG and PDF documents themselves (what their pixels look like is the
// cross-check's, tests/export/vector_crosscheck_test.cpp).
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/vector/vector_frame_writer.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "render/test_scenes.h"

namespace ndr {
namespace {
namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

fs::path out_dir() {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "tests" / "render" / "out" / "vector";
  fs::create_directories(dir);
  return dir;
}

TEST(VectorFrameWriter, SvgIsInPixelsWithOneRectangleAndEveryStroke) {
  Scene scene = test::empty_scene(4, 160, 120);
  scene.objects.push_back(test::turning_hypercube(4, 10, 0.5));
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  const fs::path svg = out_dir() / "cube.svg";
  write_vector_frame(renderer.items(), 3, workspace.list, svg, VectorFormat::kSvg);
  const std::string text = read_all(svg);
  EXPECT_NE(text.find("width=\"160px\" height=\"120px\""), std::string::npos)
      << text.substr(0, 300);
  EXPECT_EQ(count(text, "<rect"), 1u);  // the opaque background
  // Every edge (32) and every vertex dot (16) of the 4-cube is one "M … L …" in some path.
  std::size_t strokes = 0;
  for (const VectorPath& p : vector_paths(renderer.items(), 3, workspace.list))
    strokes += p.segments.size();
  EXPECT_EQ(strokes, 48u);
  EXPECT_EQ(count(text, "M "), 48u);
  EXPECT_TRUE(vector_frame_is_complete(svg, VectorFormat::kSvg));
  EXPECT_FALSE(vector_frame_is_complete(svg, VectorFormat::kPdf));
}

TEST(VectorFrameWriter, FacesAreFilledPolygonsWithTheirAlpha) {
  // The 4-cube with its 24 squares: every face is one filled path with its alpha
  // (kept even over the opaque background), and the strokes stay as before.
  Scene scene = test::empty_scene(4, 160, 120);
  scene.objects.push_back(test::turning_hypercube(4, 10, 0.5));
  build_polytope_faces(scene.objects[0].mesh, FacedShape::kHypercube, false);
  scene.objects[0].style.face_opacity = 0.3f;
  scene.objects[0].style.depth_cue = DepthCue::kNone;
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  const std::vector<VectorPath> paths = vector_paths(renderer.items(), 3, workspace.list);
  std::size_t faces = 0, strokes = 0;
  for (const VectorPath& p : paths) {
    if (!p.polygon.empty()) {
      ++faces;
      EXPECT_EQ(p.polygon.size(), 4u);  // the square, inside the picture: not clipped
      EXPECT_EQ(p.alpha, 77);           // 0.3 · 255, rounded
      EXPECT_TRUE(p.segments.empty());
    }
    strokes += p.segments.size();
  }
  EXPECT_EQ(faces, 24u);
  EXPECT_EQ(strokes, 48u);
  const fs::path svg = out_dir() / "cube_faces.svg";
  write_vector_frame(renderer.items(), 3, workspace.list, svg, VectorFormat::kSvg);
  EXPECT_EQ(count(read_all(svg), "fill-opacity:0.301961"), 24u);
}

TEST(VectorFrameWriter, TransparentBackgroundHasNoRectangle) {
  Scene scene = test::empty_scene(4, 160, 120);
  scene.image.background_alpha = 0.0f;
  scene.objects.push_back(test::turning_hypercube(4, 10, 0.5));
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  const fs::path svg = out_dir() / "transparent.svg";
  write_vector_frame(renderer.items(), 0, workspace.list, svg, VectorFormat::kSvg);
  EXPECT_EQ(count(read_all(svg), "<rect"), 0u);
}

// Runs of strokes with one colour and width share a path: the 8-cube's 1024 edges and 256 dots
// (depth cued, so their colours vary with depth) need far fewer paths than strokes.
TEST(VectorFrameWriter, JoinsRunsOfEqualStrokesIntoPaths) {
  const Scene scene = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/hypercube_8d.json");
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  const auto paths = vector_paths(renderer.items(), 30, workspace.list);
  std::size_t strokes = 0;
  for (const VectorPath& p : paths) strokes += p.segments.size();
  EXPECT_EQ(strokes, 1280u);
  EXPECT_LT(paths.size(), strokes / 3) << paths.size() << " paths";  // measured: 296
}

// An edge whose fade changes along it by more than 32 levels is its own path with a gradient
// from one end to the other: paper_fig1's frame 30 has some (measured: 15 of 47 paths); without
// the fade cue, none.
TEST(VectorFrameWriter, FadingEdgesAreGradients) {
  Scene scene = load_scene(fs::path(NDRENDER_SOURCE_DIR) / "scenes/paper_fig1.json");
  const auto gradients = [&] {
    const FrameRenderer renderer(scene);
    FrameWorkspace workspace;
    std::size_t n = 0;
    for (const VectorPath& p : vector_paths(renderer.items(), 30, workspace.list)) {
      if (p.gradient.empty()) continue;
      ++n;
      EXPECT_EQ(p.segments.size(), 1u);
      EXPECT_GE(p.gradient.size(), 2u);
      EXPECT_EQ(p.gradient.front().t, 0.0);
      EXPECT_EQ(p.gradient.back().t, 1.0);
      for (std::size_t i = 1; i < p.gradient.size(); ++i)
        EXPECT_LT(p.gradient[i - 1].t, p.gradient[i].t);
      // The fade changes the alpha alone: one straight colour along the edge.
      EXPECT_EQ(p.gradient.front().r, p.gradient.back().r);
      EXPECT_GT(std::abs(p.gradient.front().alpha - p.gradient.back().alpha), 32 / 2);
    }
    return n;
  };
  EXPECT_GE(gradients(), 5u);
  for (SceneObject& o : scene.objects) o.style.depth_cue = DepthCue::kNone;
  EXPECT_EQ(gradients(), 0u);
}

TEST(VectorFrameWriter, PdfIsCompleteAndReproducible) {
  Scene scene = test::empty_scene(4, 160, 120);
  scene.objects.push_back(test::turning_hypercube(4, 10, 0.5));
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  const fs::path a = out_dir() / "a.pdf", b = out_dir() / "b.pdf";
  write_vector_frame(renderer.items(), 2, workspace.list, a, VectorFormat::kPdf);
  write_vector_frame(renderer.items(), 2, workspace.list, b, VectorFormat::kPdf);
  const std::string text = read_all(a);
  EXPECT_EQ(text.rfind("%PDF-", 0), 0u);
  EXPECT_NE(text.find("/MediaBox [ 0 0 160 120 ]"), std::string::npos);
  EXPECT_EQ(text, read_all(b));  // the creation date is fixed
  EXPECT_TRUE(vector_frame_is_complete(a, VectorFormat::kPdf));
  // Cut short, it is not complete.
  std::ofstream(a, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() / 2);
  EXPECT_FALSE(vector_frame_is_complete(a, VectorFormat::kPdf));
  EXPECT_FALSE(vector_frame_is_complete(out_dir() / "missing.pdf", VectorFormat::kPdf));
}

// A failed write leaves no file under the final name (here: a folder that does not exist).
TEST(VectorFrameWriter, FailedWriteLeavesNoFile) {
  Scene scene = test::empty_scene(4, 160, 120);
  scene.objects.push_back(test::turning_hypercube(4, 10, 0.5));
  const FrameRenderer renderer(scene);
  FrameWorkspace workspace;
  const fs::path target = out_dir() / "no-such-folder" / "frame.svg";
  EXPECT_THROW(write_vector_frame(renderer.items(), 0, workspace.list, target, VectorFormat::kSvg),
               Error);
  EXPECT_FALSE(fs::exists(target));
}

}  // namespace
}  // namespace ndr
