#include <ndrender/raster/hidden_lines.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ndr {

namespace {

// t ∈ [lo, hi] where g0 + t·g1 ≥ 0, intersected into [lo, hi]; false when that is empty.
bool keep_where_positive(double g0, double g1, double& lo, double& hi) {
  if (g1 == 0) return g0 >= 0;
  const double t = -g0 / g1;
  if (g1 > 0)
    lo = std::max(lo, t);
  else
    hi = std::min(hi, t);
  return lo < hi;
}

int cell_of(double v, int cells, int size) {
  const double c = std::floor(v / size);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cells - 1)));
}

}  // namespace

void FaceOcclusion::build(std::span<const PreparedFace> faces, std::span<const FaceSide> sides,
                          int width, int height, double bias) {
  faces_ = faces;
  sides_ = sides;
  bias_ = bias;
  cells_x_ = std::max(1, (width + kCell - 1) / kCell);
  cells_y_ = std::max(1, (height + kCell - 1) / kCell);
  cell_start_.assign(std::size_t(cells_x_) * cells_y_ + 1, 0);
  const auto each_cell = [&](const PreparedFace& f, auto&& fn) {
    const int cx0 = cell_of(f.x0, cells_x_, kCell), cx1 = cell_of(f.x1, cells_x_, kCell);
    const int cy0 = cell_of(f.y0, cells_y_, kCell), cy1 = cell_of(f.y1, cells_y_, kCell);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) fn(std::size_t(cy) * cells_x_ + cx);
  };
  for (const PreparedFace& f : faces) each_cell(f, [&](std::size_t c) { ++cell_start_[c + 1]; });
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_faces_.resize(cell_start_.back());
  std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < faces.size(); ++i)
    each_cell(faces[i], [&](std::size_t c) { cell_faces_[next[c]++] = i; });
  seen_.assign(faces.size(), 0);
  query_ = 0;
}

template <class Fn>
void FaceOcclusion::for_each_candidate(const PixelPoint& a, const PixelPoint& b, Fn&& fn) const {
  if (faces_.empty()) return;
  if (++query_ == 0) std::fill(seen_.begin(), seen_.end(), 0), query_ = 1;
  constexpr double kGrow = 1.0;  // a cell's faces reach up to their boxes' edges
  const double y_lo = std::min(a.y, b.y) - kGrow, y_hi = std::max(a.y, b.y) + kGrow;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const int row_lo = cell_of(y_lo, cells_y_, kCell), row_hi = cell_of(y_hi, cells_y_, kCell);
  for (int row = row_lo; row <= row_hi; ++row) {
    // The segment's x range inside the row's slab (grown), as its parameters there.
    double t0 = 0, t1 = 1;
    if (dy != 0) {
      double ta = (row * kCell - kGrow - a.y) / dy, tb = ((row + 1) * kCell + kGrow - a.y) / dy;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(0.0, ta), t1 = std::min(1.0, tb);
      if (t0 > t1) continue;
    }
    const double xa = a.x + t0 * dx, xb = a.x + t1 * dx;
    const int col_lo = cell_of(std::min(xa, xb) - kGrow, cells_x_, kCell);
    const int col_hi = cell_of(std::max(xa, xb) + kGrow, cells_x_, kCell);
    for (int col = col_lo; col <= col_hi; ++col) {
      const std::size_t c = std::size_t(row) * cells_x_ + col;
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const std::uint32_t f = cell_faces_[k];
        if (seen_[f] == query_) continue;
        seen_[f] = query_;
        fn(f);
      }
    }
  }
}

void FaceOcclusion::hidden_intervals(const PixelPoint& a, const PixelPoint& b,
                                     std::vector<std::pair<double, double>>& out) const {
  out.clear();
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    return;
  const double dx = b.x - a.x, dy = b.y - a.y, dz = b.depth - a.depth;
  for_each_candidate(a, b, [&](std::uint32_t index) {
    const PreparedFace& f = faces_[index];
    double lo = 0, hi = 1;
    const FaceSide* side = sides_.data() + f.first_side;
    for (std::uint32_t k = 0; k < f.side_count; ++k) {
      const double g0 = double(side[k].nx) * a.x + double(side[k].ny) * a.y + side[k].c - kInset;
      const double g1 = double(side[k].nx) * dx + double(side[k].ny) * dy;
      if (!keep_where_positive(g0, g1, lo, hi)) return;
    }
    // Nearer by more than δ: z(t) − D(q(t)) − δ ≥ 0.
    const double d_a = double(f.d0) + double(f.ddx) * a.x + double(f.ddy) * a.y;
    const double h0 = a.depth - d_a - bias_;
    const double h1 = dz - (double(f.ddx) * dx + double(f.ddy) * dy);
    if (!keep_where_positive(h0, h1, lo, hi)) return;
    out.emplace_back(lo, hi);
  });
  if (out.size() < 2) return;
  std::sort(out.begin(), out.end());
  std::size_t kept = 0;
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (out[i].first <= out[kept].second)
      out[kept].second = std::max(out[kept].second, out[i].second);
    else
      out[++kept] = out[i];
  }
  out.resize(kept + 1);
}

bool FaceOcclusion::hides(const PixelPoint& p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  bool hidden = false;
  for_each_candidate(p, p, [&](std::uint32_t index) {
    if (hidden) return;
    const PreparedFace& f = faces_[index];
    const FaceSide* side = sides_.data() + f.first_side;
    for (std::uint32_t k = 0; k < f.side_count; ++k)
      if (double(side[k].nx) * p.x + double(side[k].ny) * p.y + side[k].c < kInset) return;
    const double d = double(f.d0) + double(f.ddx) * p.x + double(f.ddy) * p.y;
    hidden = d < p.depth - bias_;
  });
  return hidden;
}

}  // namespace ndr
