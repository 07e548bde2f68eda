#include <ndrender/raster/edge_pieces.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace ndr {

namespace {

// Liang–Barsky: the parameters [t0, t1] of the piece inside `clip`, or nullopt.
std::optional<std::pair<double, double>> clipped(const EdgePiece& piece, const PixelBox& clip) {
  const double ax = piece.a.x, ay = piece.a.y;
  const double dx = piece.b.x - ax, dy = piece.b.y - ay;
  if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(dx) || !std::isfinite(dy))
    return std::nullopt;
  double t0 = 0, t1 = 1;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - clip.x0, clip.x1 - ax, ay - clip.y0, clip.y1 - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return std::nullopt;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return std::nullopt;
  }
  return std::pair{t0, t1};
}

EdgePiece part(const EdgePiece& piece, double t0, double t1, double length) {
  EdgePiece p = piece;
  p.a = piece_point(piece, t0);
  p.b = piece_point(piece, t1);
  p.phase = static_cast<float>(piece.phase + t0 * length);
  return p;
}

}  // namespace

PixelPoint piece_point(const EdgePiece& piece, double t) {
  return {piece.a.x + t * (piece.b.x - piece.a.x), piece.a.y + t * (piece.b.y - piece.a.y),
          piece.a.depth + t * (piece.b.depth - piece.a.depth)};
}

double piece_length(const EdgePiece& piece) {
  return std::hypot(piece.b.x - piece.a.x, piece.b.y - piece.a.y);
}

void split_at_intervals(const EdgePiece& piece, std::span<const std::pair<double, double>> hidden,
                        std::vector<EdgePiece>& out) {
  constexpr double kShortest = 1e-6;
  const double length = piece_length(piece);
  double t = 0;
  const auto add = [&](double lo, double hi, bool is_hidden) {
    if (hi - lo < kShortest) return;
    EdgePiece p = part(piece, lo, hi, length);
    p.hidden = piece.hidden || is_hidden;
    out.push_back(p);
  };
  for (const auto& [lo, hi] : hidden) {
    add(t, lo, false);
    add(lo, hi, true);
    t = hi;
  }
  add(t, 1.0, false);
}

void append_dashes(const EdgePiece& piece, const DashPattern& pattern, const PixelBox& clip,
                   std::vector<EdgePiece>& out) {
  const auto range = clipped(piece, clip);
  if (!range) return;
  const double length = piece_length(piece);
  const double period = static_cast<double>(pattern.on) + pattern.off;
  if (period < kMinDashPeriod) {
    out.push_back(part(piece, range->first, range->second, length));
    return;
  }
  if (!(length > 0)) {  // a point: drawn when it falls on a dash
    if (std::fmod(static_cast<double>(piece.phase), period) <= pattern.on) out.push_back(piece);
    return;
  }
  const double s0 = piece.phase + range->first * length;
  const double s1 = piece.phase + range->second * length;
  const double first = std::floor(s0 / period), last = std::floor(s1 / period);
  for (double k = first; k <= last; ++k) {
    const double lo = std::max(s0, k * period), hi = std::min(s1, k * period + pattern.on);
    // A dash needs some length inside the piece (the next piece draws one that starts at its
    // end); a dot (on = 0) is the piece's when it lies in [s0, s1).
    if (pattern.on > 0 ? !(lo < hi) : !(lo == hi && lo < s1)) continue;
    out.push_back(part(piece, (lo - piece.phase) / length, (hi - piece.phase) / length, length));
  }
}

}  // namespace ndr
