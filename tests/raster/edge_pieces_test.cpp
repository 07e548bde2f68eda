// Edge pieces and dashes (raster/edge_pieces.h): dash k of a pattern [on, off] covers the arc
// lengths [k·p, k·p + on]; the phase carries the pattern from one piece of an edge to the next,
// so cutting an edge into pieces leaves its dashes where they were; a dash of length 0 is a dot;
// only the part inside the clip rectangle is cut.
#include <gtest/gtest.h>
#include <ndrender/raster/edge_pieces.h>

#include <random>
#include <vector>

namespace ndr {
namespace {

EdgePiece horizontal(double x0, double x1, float phase = 0) {
  return {{x0, 10, 1}, {x1, 10, 2}, phase, 7, false};
}

const PixelBox kWide{-1e6, -1e6, 1e6, 1e6};

// The dashes as arc-length intervals along the edge, [phase, phase + length].
std::vector<std::pair<double, double>> spans(const std::vector<EdgePiece>& pieces) {
  std::vector<std::pair<double, double>> out;
  for (const EdgePiece& p : pieces) out.emplace_back(p.phase, p.phase + piece_length(p));
  return out;
}

TEST(EdgePieces, DashesCoverTheOnPartsOfEachPeriod) {
  std::vector<EdgePiece> out;
  append_dashes(horizontal(0, 20), {4, 3}, kWide, out);
  ASSERT_EQ(out.size(), 3u);
  const auto s = spans(out);
  // Float phases: exact for these small integers.
  EXPECT_EQ(s[0], (std::pair<double, double>{0, 4}));
  EXPECT_EQ(s[1], (std::pair<double, double>{7, 11}));
  EXPECT_EQ(s[2], (std::pair<double, double>{14, 18}));
  for (const EdgePiece& p : out) {
    EXPECT_EQ(p.item, 7u);
    EXPECT_DOUBLE_EQ(p.a.x, p.phase);             // along x from 0: the arc length is x
    EXPECT_DOUBLE_EQ(p.a.depth, 1 + p.a.x / 20);  // depths interpolated with the ends
  }
}

TEST(EdgePieces, APhaseShiftsThePattern) {
  std::vector<EdgePiece> out;
  append_dashes(horizontal(0, 20, 5), {4, 3}, kWide, out);  // arc lengths 5 … 25
  const auto s = spans(out);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], (std::pair<double, double>{7, 11}));
  EXPECT_EQ(s[2], (std::pair<double, double>{21, 25}));
  EXPECT_DOUBLE_EQ(out[0].a.x, 2);  // arc length 7 is 2 px from the start
}

// An edge cut into pieces at random places (as hidden lines or a curve cut it), each dashed from
// its own phase, gives the dashes of the whole edge.
TEST(EdgePieces, PhaseCarriesTheDashesAcrossPieces) {
  const std::uint32_t seed = 29;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> cut(0.0, 1.0);
  const EdgePiece whole{{3, 4, 0}, {203, 154, 1}, 0, 1, false};  // length 250
  std::vector<EdgePiece> reference;
  append_dashes(whole, {6, 4}, kWide, reference);
  std::vector<double> cuts{cut(random), cut(random), cut(random)};
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> intervals{{cuts[0], cuts[1]}, {cuts[2], 1.0}};
  std::vector<EdgePiece> pieces, dashed;
  split_at_intervals(whole, intervals, pieces);
  ASSERT_EQ(pieces.size(), 4u) << "seed " << seed;
  for (const EdgePiece& p : pieces) append_dashes(p, {6, 4}, kWide, dashed);
  // A dash cut by a piece's end becomes two dashes that meet: join them back.
  std::vector<std::pair<double, double>> joined;
  for (const auto& s : spans(dashed)) {
    if (!joined.empty() && std::abs(joined.back().second - s.first) < 1e-3)
      joined.back().second = s.second;
    else
      joined.push_back(s);
  }
  const auto expected = spans(reference);
  ASSERT_EQ(joined.size(), expected.size()) << "seed " << seed;
  // 10⁻³ px: float phases of arc lengths up to 250 px (ulp 1.5·10⁻⁵) summed over a few pieces.
  for (std::size_t i = 0; i < joined.size(); ++i) {
    EXPECT_NEAR(joined[i].first, expected[i].first, 1e-3) << i << ", seed " << seed;
    EXPECT_NEAR(joined[i].second, expected[i].second, 1e-3) << i << ", seed " << seed;
  }
  // The split keeps the pieces' kinds: the intervals are hidden, the rest not.
  EXPECT_FALSE(pieces[0].hidden);
  EXPECT_TRUE(pieces[1].hidden);
  EXPECT_FALSE(pieces[2].hidden);
  EXPECT_TRUE(pieces[3].hidden);
}

TEST(EdgePieces, ZeroLengthDashesAreDots) {
  std::vector<EdgePiece> out;
  append_dashes(horizontal(0, 12), {0, 5}, kWide, out);
  ASSERT_EQ(out.size(), 3u);  // at 0, 5 and 10
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_DOUBLE_EQ(out[i].a.x, 5.0 * i);
    EXPECT_DOUBLE_EQ(out[i].b.x, out[i].a.x);
  }
}

TEST(EdgePieces, ShortPeriodsAreSolidAndOnlyTheClipIsCut) {
  std::vector<EdgePiece> out;
  append_dashes(horizontal(0, 20), {0.3f, 0.3f}, kWide, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(piece_length(out[0]), 20);
  // An edge from far outside the picture: only its part in the clip rectangle is dashed.
  out.clear();
  append_dashes(horizontal(-1e9, 100), {4, 4}, {0, 0, 64, 64}, out);
  EXPECT_EQ(out.size(), 8u);  // 64 px of period 8
  for (const EdgePiece& p : out) {
    EXPECT_GE(p.a.x, 0);
    EXPECT_LE(p.b.x, 64);
  }
}

}  // namespace
}  // namespace ndr
