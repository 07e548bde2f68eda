// The slice tour (scenes/README.md, Slice tours) as drawn: at every frame the dots drawn are
// exactly the points within half_width of the projection plane through the anchor, counted
// against a direct computation from the point file and the tour's pose; the others are hidden,
// or drawn at outside_opacity; and the keys' errors.
#include <gtest/gtest.h>
#include <ndrender/raster/draw_list.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "scene/scene_text.h"

namespace ndr {
namespace {

using test::build_scene_text;
using test::scene_error;

std::string shell_ball_tour(const std::string& slice) {
  return R"({"dim": 4, "camera": {"projection": "orthographic"}, "image": {"width": 200,
      "height": 200}, "objects": [{"shape": {"type": "points", "file": "data/shell_ball_4d.csv"},
      "style": {"vertex_radius": 1.5, "depth_cue": "none"},
      "tour": {"type": "grand", "targets": 3, "seed": 11, "frames_per_target": 20,
               "slice": )" +
         slice + "}}]}";
}

// The points of scenes/data/shell_ball_4d.csv (4 × N), read here: the first four columns of every
// line after the comment and the header.
Eigen::MatrixXd shell_ball_points() {
  std::ifstream in(std::filesystem::path(NDRENDER_SOURCE_DIR) / "scenes/data/shell_ball_4d.csv");
  std::string line;
  std::vector<std::array<double, 4>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    std::istringstream fields(line);
    std::array<double, 4> p{};
    std::string field;
    for (double& x : p) {
      std::getline(fields, field, ',');
      x = std::stod(field);
    }
    rows.push_back(p);
  }
  Eigen::MatrixXd points(4, static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (int i = 0; i < 4; ++i) points(i, static_cast<Eigen::Index>(k)) = rows[k][i];
  return points;
}

// The vertices drawn at `frame` with a non-zero alpha, and each one's alpha.
std::map<std::uint32_t, float> drawn_dots(const Scene& scene, int frame) {
  const DrawItems items(scene, {}, false);
  DrawList list;
  items.build(frame, list);
  std::map<std::uint32_t, float> dots;
  std::vector<double> scratch;
  for (std::size_t pos = 0; pos < list.size(); ++pos) {
    const CoverageProfile* profile = nullptr;
    const auto stroke = list.stroke(pos, scratch, profile);
    if (stroke && stroke->first.color.a > 0) dots[list.item(pos)] = stroke->first.color.a;
  }
  return dots;
}

// The drawn dots at each frame against the points p with ‖(I − FFᵀ)(p − anchor)‖ ≤ h, F the
// projection plane of an unmoved orthographic camera: the pose's first two rows.
void expect_slab(const Scene& scene, const Eigen::VectorXd& anchor, double h) {
  const Eigen::MatrixXd points = shell_ball_points();
  ASSERT_EQ(points.cols(), 2400);
  for (const int frame : {0, 7, 20, 33, 40}) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const Eigen::MatrixXd f = scene.objects[0].motion.at(frame).rotation.topRows(2).transpose();
    std::set<std::uint32_t> inside;
    std::size_t near_face = 0;
    for (Eigen::Index v = 0; v < points.cols(); ++v) {
      const Eigen::VectorXd u = points.col(v) - anchor;
      const double distance = (u - f * (f.transpose() * u)).norm();
      // 1e-9: a point this close to the slab's face could fall either way by rounding.
      if (std::abs(distance - h) < 1e-9) ++near_face;
      if (distance <= h) inside.insert(static_cast<std::uint32_t>(v));
    }
    ASSERT_EQ(near_face, 0u);
    std::set<std::uint32_t> drawn;
    for (const auto& [v, alpha] : drawn_dots(scene, frame)) drawn.insert(v);
    EXPECT_EQ(drawn, inside);
    // A slab: neither nothing nor everything (about 9 % of the shell and 17 % of the ball
    // through the centre).
    EXPECT_GT(inside.size(), 50u);
    EXPECT_LT(inside.size(), 600u);
  }
}

TEST(SliceTour, DrawsExactlyThePointsWithinTheSlab) {
  const Scene scene = build_scene_text(shell_ball_tour(R"({"half_width": 0.3})"));
  expect_slab(scene, shell_ball_points().rowwise().mean(), 0.3);
}

TEST(SliceTour, TheAnchorPlacesTheSlab) {
  const Scene scene =
      build_scene_text(shell_ball_tour(R"({"half_width": 0.25, "anchor": [0.6, 0, -0.2, 0]})"));
  expect_slab(scene, Eigen::Vector4d(0.6, 0, -0.2, 0), 0.25);
}

TEST(SliceTour, OutsideOpacityDrawsTheOthersFaintly) {
  const Scene hidden = build_scene_text(shell_ball_tour(R"({"half_width": 0.3})"));
  const Scene faint =
      build_scene_text(shell_ball_tour(R"({"half_width": 0.3, "outside_opacity": 0.25})"));
  const std::map<std::uint32_t, float> in = drawn_dots(hidden, 13), all = drawn_dots(faint, 13);
  EXPECT_EQ(all.size(), 2400u);
  for (const auto& [v, alpha] : all) {
    if (in.count(v))
      EXPECT_EQ(alpha, in.at(v)) << v;
    else
      EXPECT_FLOAT_EQ(alpha, 0.25f * in.begin()->second) << v;
  }
}

TEST(SliceTour, KeysAreCheckedWhereTheyAre) {
  EXPECT_NE(scene_error(shell_ball_tour("{}")).find("has no \"half_width\""), std::string::npos);
  EXPECT_NE(scene_error(shell_ball_tour(R"({"half_width": 0})")).find("half_width"),
            std::string::npos);
  EXPECT_NE(scene_error(shell_ball_tour(R"({"half_width": 1, "outside_opacity": 1})"))
                .find("outside_opacity"),
            std::string::npos);
  EXPECT_NE(scene_error(shell_ball_tour(R"({"half_width": 1, "anchor": [0, 0]})")).find("anchor"),
            std::string::npos);
  EXPECT_NE(scene_error(R"({"dim": 4, "objects": [{"shape": "hypercube", "tour": {"type":
      "grand", "targets": 2, "slice": {"half_width": 1}}}]})")
                .find("expected a \"points\" shape"),
            std::string::npos);
  EXPECT_NE(scene_error(R"({"dim": 4, "objects": [{"shape": {"type": "points", "file":
      "data/shell_ball_4d.csv"}, "slice": {"thickness": 0.2}, "tour": {"type": "grand",
      "targets": 2, "slice": {"half_width": 1}}}]})")
                .find("expected one slice"),
            std::string::npos);
}

}  // namespace
}  // namespace ndr
