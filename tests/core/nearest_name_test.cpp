#include <gtest/gtest.h>
#include <ndrender/core/nearest_name.h>

namespace ndr {
namespace {

TEST(NearestName, SuggestsCloseKeysOnly) {
  const std::vector<std::string> keys = {"edge_color", "vertex_color", "opacity", "edge_width"};
  EXPECT_EQ(nearest_name("edge_colour", keys), "edge_color");
  EXPECT_EQ(nearest_name("opacty", keys), "opacity");
  EXPECT_EQ(nearest_name("Edge_Width", keys), "edge_width");  // case does not count
  EXPECT_EQ(nearest_name("banana", keys), std::nullopt);
}

TEST(EditDistance, CountsATranspositionAsOneEdit) {
  EXPECT_EQ(edit_distance("fram", "frame"), 1u);
  EXPECT_EQ(edit_distance("fraem", "frame"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

}  // namespace
}  // namespace ndr
