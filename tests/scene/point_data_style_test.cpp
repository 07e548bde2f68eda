// Colour and size from data (scene/point_data_style.h) over any span of finite values: a column
// from −1e308 to 1e308 spans more than the largest double, and its colours and dot sizes must still
// be those of the values' positions in it, finite and in order, as over a small span.
#include <gtest/gtest.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;

// A points object of four rows whose column v holds `values`, coloured and sized by v; with
// `range`, also "color_range": range.
SceneObject styled_points(const std::vector<std::string>& values, const std::string& range = "") {
  const fs::path dir = fs::path(NDRENDER_BINARY_DIR) / "test_output" / "point_data_style";
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "values.csv");
    csv << "x0,x1,x2,v\n";
    for (std::size_t i = 0; i < values.size(); ++i) csv << i << ",0,0," << values[i] << "\n";
  }
  const std::string text =
      R"({"dim": 3, "objects": [{"shape": {"type": "points", "file": "values.csv",
      "color_by": "v", "size_by": "v", "size_range": [1, 5])" +
      (range.empty() ? "" : ", \"color_range\": " + range) + "}}]}";
  return build_scene(parse_scene(text, (dir / "s.json").string(), dir.string())).objects.at(0);
}

bool finite(const LinearRgb& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

// The values' positions in their span, 0, ¼, ½ and 1, give the map's colours there and the radii
// 1, 2, 3, 5 px, whatever the span: the ends exactly (positions 0 and 1), ¼ and ½ within 0.01 (the
// decimal text rounds the values, so their positions are near ¼ and ½, not at them).
TEST(PointDataStyle, AnySpanOfFiniteValuesKeepsItsPositions) {
  const SceneObject small = styled_points({"0", "1", "2", "4"});
  ASSERT_EQ(small.vertex_colors.size(), 4u);
  EXPECT_EQ(small.vertex_colors[0], sample_color_map(ColorMapKind::kViridis, 0));
  EXPECT_EQ(small.vertex_colors[3], sample_color_map(ColorMapKind::kViridis, 1));
  EXPECT_EQ(small.vertex_radii_px, (std::vector<float>{1, 2, 3, 5}));
  const std::vector<std::vector<std::string>> spans = {
      {"-1e308", "-5e307", "0", "1e308"},  // the span overflows: 2e308
      {"-1.7976931348623157e308", "-8.988465674311579e307", "0", "1.7976931348623157e308"},
      {"1e308", "1.175e308", "1.35e308", "1.7e308"},  // all large, the span fits
      {"-1e-300", "-5e-301", "0", "1e-300"}};         // all tiny
  for (const auto& values : spans) {
    const SceneObject o = styled_points(values);
    ASSERT_EQ(o.vertex_colors.size(), 4u);
    for (const LinearRgb& c : o.vertex_colors) EXPECT_TRUE(finite(c)) << values[0];
    EXPECT_EQ(o.vertex_colors[0], small.vertex_colors[0]) << values[0];
    EXPECT_EQ(o.vertex_colors[3], small.vertex_colors[3]) << values[0];
    for (int i : {1, 2}) {
      const LinearRgb a = o.vertex_colors[i], b = small.vertex_colors[i];
      EXPECT_NEAR(a.g, b.g, 0.01) << values[0] << " row " << i;
    }
    EXPECT_EQ(o.vertex_radii_px, small.vertex_radii_px) << values[0];
  }
}

// A color_range wider than the largest double maps its ends and middle likewise, and a value past
// it (clip) takes the end colour.
TEST(PointDataStyle, AColorRangeOfAnySpanMapsItsEnds) {
  const SceneObject o = styled_points({"-1e308", "0", "1e308", "1.7e308"}, "[-1e308, 1e308]");
  ASSERT_EQ(o.vertex_colors.size(), 4u);
  EXPECT_EQ(o.vertex_colors[0], sample_color_map(ColorMapKind::kViridis, 0));
  EXPECT_EQ(o.vertex_colors[1], sample_color_map(ColorMapKind::kViridis, 0.5));
  EXPECT_EQ(o.vertex_colors[2], sample_color_map(ColorMapKind::kViridis, 1));
  EXPECT_EQ(o.vertex_colors[3], sample_color_map(ColorMapKind::kViridis, 1));
  // A narrow range, and values far past it either way: the end colours, never NaN.
  const SceneObject n = styled_points({"-1.7e308", "0", "1", "1.7e308"}, "[0, 1]");
  EXPECT_EQ(n.vertex_colors[0], sample_color_map(ColorMapKind::kViridis, 0));
  EXPECT_EQ(n.vertex_colors[3], sample_color_map(ColorMapKind::kViridis, 1));
}

}  // namespace
}  // namespace ndr
