#include <ndrender/overlay/label_placement.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ndr {

namespace {

constexpr int kRings = 6;
constexpr double kRingStep = 0.5;  // × the font size
constexpr double kHaloReach = 0.15;
constexpr double kLabelCost = 1e6, kOutsideCost = 1e5, kDotCost = 1e4, kStrokeCost = 10;
constexpr Anchor kPriority[8] = {Anchor::kTopRight,   Anchor::kTopLeft, Anchor::kBottomRight,
                                 Anchor::kBottomLeft, Anchor::kRight,   Anchor::kLeft,
                                 Anchor::kTop,        Anchor::kBottom};

bool circle_meets_box(double x, double y, double r, const LabelBox& b) {
  const double cx = std::clamp(x, b.x0, b.x1), cy = std::clamp(y, b.y0, b.y1);
  return (cx - x) * (cx - x) + (cy - y) * (cy - y) < r * r;
}

// Liang–Barsky: whether the segment a–b passes through the box.
bool segment_meets_box(double ax, double ay, double bx, double by, const LabelBox& b) {
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - b.x0, b.x1 - ax, ay - b.y0, b.y1 - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

bool inside(const LabelBox& b, int width, int height) {
  return b.x0 >= 0 && b.y0 >= 0 && b.x1 <= width && b.y1 <= height;
}

// The box of a text whose origin is (x, baseline), grown by `pad`.
LabelBox text_box(double x, double baseline, const TextExtent& e, double pad) {
  return {x - pad, baseline - e.ascent - pad, x + e.width + pad, baseline + e.descent + pad};
}

}  // namespace

LabelPlacer::LabelPlacer(int width, int height, double cell)
    : width_(width), height_(height), cell_(std::max(cell, 4.0)) {
  nx_ = std::max(1, static_cast<int>(std::ceil(width_ / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(height_ / cell_)));
  cells_.resize(static_cast<std::size_t>(nx_) * ny_);
}

int LabelPlacer::cell_x(double x) const {
  if (!(x > 0)) return 0;
  return std::min(nx_ - 1, static_cast<int>(x / cell_));
}
int LabelPlacer::cell_y(double y) const {
  if (!(y > 0)) return 0;
  return std::min(ny_ - 1, static_cast<int>(y / cell_));
}

void LabelPlacer::add(const Obstacle& o, double x0, double y0, double x1, double y1) {
  if (!(x1 >= 0 && y1 >= 0 && x0 <= width_ && y0 <= height_)) return;  // off the picture
  const int index = static_cast<int>(obstacles_.size());
  obstacles_.push_back(o);
  stamp_.push_back(0);
  for (int cy = cell_y(y0); cy <= cell_y(y1); ++cy)
    for (int cx = cell_x(x0); cx <= cell_x(x1); ++cx)
      cells_[static_cast<std::size_t>(cy) * nx_ + cx].push_back(index);
}

void LabelPlacer::add_dot(double x, double y, double radius) {
  if (!(std::isfinite(x) && std::isfinite(y) && radius > 0)) return;
  add({Obstacle::kDot, x, y, x, y, radius}, x - radius, y - radius, x + radius, y + radius);
}

void LabelPlacer::add_box(const LabelBox& b) {
  add({Obstacle::kBox, b.x0, b.y0, b.x1, b.y1, 0}, b.x0, b.y0, b.x1, b.y1);
}

void LabelPlacer::add_stroke(double ax, double ay, double bx, double by) {
  if (!(std::isfinite(ax) && std::isfinite(ay) && std::isfinite(bx) && std::isfinite(by))) return;
  // Clipped to the picture, then listed in the cells along it (sampled every half cell, and the
  // two cells beside a diagonal step, so that no cell it crosses is missed).
  LabelBox picture{0, 0, double(width_), double(height_)};
  if (!segment_meets_box(ax, ay, bx, by, picture)) return;
  const int index = static_cast<int>(obstacles_.size());
  obstacles_.push_back({Obstacle::kStroke, ax, ay, bx, by, 0});
  stamp_.push_back(0);
  const double length = std::hypot(bx - ax, by - ay);
  const int steps = std::min(100000, static_cast<int>(std::ceil(2 * length / cell_)) + 1);
  int px = -1, py = -1;
  const auto mark = [&](int cx, int cy) {
    std::vector<int>& c = cells_[static_cast<std::size_t>(cy) * nx_ + cx];
    if (c.empty() || c.back() != index) c.push_back(index);
  };
  for (int i = 0; i <= steps; ++i) {
    const double t = steps > 0 ? double(i) / steps : 0;
    const double x = ax + t * (bx - ax), y = ay + t * (by - ay);
    if (x < -cell_ || y < -cell_ || x > width_ + cell_ || y > height_ + cell_) continue;
    const int cx = cell_x(x), cy = cell_y(y);
    if (px >= 0 && cx != px && cy != py) {
      mark(px, cy);
      mark(cx, py);
    }
    mark(cx, cy);
    px = cx;
    py = cy;
  }
}

template <class Fn>
void LabelPlacer::each_near(const LabelBox& b, Fn&& fn) {
  if (++now_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    now_ = 1;
  }
  for (int cy = cell_y(b.y0); cy <= cell_y(b.y1); ++cy)
    for (int cx = cell_x(b.x0); cx <= cell_x(b.x1); ++cx)
      for (const int i : cells_[static_cast<std::size_t>(cy) * nx_ + cx]) {
        if (stamp_[i] == now_) continue;
        stamp_[i] = now_;
        fn(obstacles_[i]);
      }
}

LabelPlacement LabelPlacer::candidate(const Label& l, Anchor side, int ring) {
  const int a = static_cast<int>(side);
  const int col = a % 3 - 1, row = a / 3 - 1;  // −1, 0, +1: left/top, centre, right/bottom
  const double s = l.size, extra = ring * kRingStep * s;
  const bool diagonal = col != 0 && row != 0;
  const double g = 0.2 * s + (diagonal ? 0.7 : 1.0) * l.radius + extra;
  const TextExtent& e = l.extent;
  LabelPlacement p;
  p.size = s;
  p.ring = ring;
  p.x = col > 0 ? l.x + g : col < 0 ? l.x - g - e.width : l.x - 0.5 * e.width;
  p.baseline = row < 0 ? l.y - g : row > 0 ? l.y + g + e.ascent : l.y - 0.5 * e.height() + e.ascent;
  if (side == Anchor::kCenter) p.baseline = l.y - 0.5 * e.height() + e.ascent;
  p.box = text_box(p.x, p.baseline, e, kHaloReach * s);
  return p;
}

double LabelPlacer::cost(const LabelPlacement& p, const Label& l, int rank) {
  double c = rank;
  if (!inside(p.box, width_, height_)) c += kOutsideCost;
  each_near(p.box, [&](const Obstacle& o) {
    switch (o.kind) {
      case Obstacle::kBox:
        if (p.box.overlaps({o.ax, o.ay, o.bx, o.by})) c += kLabelCost;
        break;
      case Obstacle::kDot:
        if (!(o.ax == l.x && o.ay == l.y) && circle_meets_box(o.ax, o.ay, o.r, p.box))
          c += kDotCost;
        break;
      case Obstacle::kStroke:
        if (segment_meets_box(o.ax, o.ay, o.bx, o.by, p.box)) c += kStrokeCost;
        break;
    }
  });
  return c;
}

int LabelPlacer::clutter(const LabelBox& b) {
  int n = 0;
  each_near(b, [&](const Obstacle& o) {
    switch (o.kind) {
      case Obstacle::kBox:
        n += b.overlaps({o.ax, o.ay, o.bx, o.by});
        break;
      case Obstacle::kDot:
        n += circle_meets_box(o.ax, o.ay, o.r, b);
        break;
      case Obstacle::kStroke:
        n += segment_meets_box(o.ax, o.ay, o.bx, o.by, b);
        break;
    }
  });
  return n;
}

LabelPlacement LabelPlacer::place(const Label& l) {
  LabelPlacement best;
  if (l.fixed) {
    best = candidate(l, l.side, 0);
    best.x += l.dx;
    best.baseline += l.dy;
    best.box = text_box(best.x, best.baseline, l.extent, kHaloReach * l.size);
  } else {
    double best_cost = INFINITY;
    for (int ring = 0; ring < kRings && !(best_cost < kDotCost); ++ring) {
      for (int rank = 0; rank < 8; ++rank) {
        const LabelPlacement p = candidate(l, kPriority[rank], ring);
        const double c = cost(p, l, rank) + ring * 8;
        if (c < best_cost) {
          best_cost = c;
          best = p;
        }
      }
    }
    if (best.ring > 0) {
      // From the dot's rim to the nearest point of the box.
      const double nx = std::clamp(l.x, best.box.x0, best.box.x1);
      const double ny = std::clamp(l.y, best.box.y0, best.box.y1);
      const double d = std::hypot(nx - l.x, ny - l.y);
      if (d > l.radius + 1) {
        best.leader = true;
        best.lx0 = l.x + (nx - l.x) * (l.radius + 1) / d;
        best.ly0 = l.y + (ny - l.y) * (l.radius + 1) / d;
        best.lx1 = nx;
        best.ly1 = ny;
      }
    }
  }
  add_box(best.box);
  return best;
}

std::vector<LabelPlacement> place_axis_labels(
    const std::vector<AxisLabel>& labels, double size, int width, int height,
    const std::function<TextExtent(const std::string&, double)>& measure) {
  std::vector<std::size_t> order(labels.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return labels[a].length > labels[b].length;
  });
  std::vector<LabelPlacement> out(labels.size());
  std::vector<LabelBox> placed;
  const auto free = [&](const LabelBox& b) {
    if (!inside(b, width, height)) return false;
    for (const LabelBox& o : placed)
      if (b.overlaps(o)) return false;
    return true;
  };
  const auto centred = [](double cx, double cy, const TextExtent& e, double s) {
    LabelPlacement p;
    p.size = s;
    p.x = cx - 0.5 * e.width;
    p.baseline = cy + 0.5 * e.height() - e.descent;
    p.box = text_box(p.x, p.baseline, e, 0.1 * s);
    return p;
  };
  for (const std::size_t i : order) {
    const AxisLabel& a = labels[i];
    bool done = false;
    LabelPlacement p;
    for (const double shrink : {1.0, 0.85, 0.7}) {
      const double s = size * shrink;
      const TextExtent e = measure(a.text, s);
      for (int step = 0; step < 8 && !done; ++step) {
        const double d = (0.75 + 0.35 * step) * s;
        p = centred(a.tx + a.ux * d, a.ty + a.uy * d, e, s);
        done = free(p.box);
      }
      if (done) break;
    }
    if (!done) {
      const double s = 0.7 * size;
      const TextExtent e = measure(a.text, s);
      const LabelPlacement first = centred(a.tx + a.ux * 0.75 * s, a.ty + a.uy * 0.75 * s, e, s);
      p = first;
      for (int ring = 1; ring <= 60 && !done; ++ring) {
        for (int k = 0; k < 16 && !done; ++k) {
          const double angle = std::atan2(a.uy, a.ux) + k * (M_PI / 8);
          const double d = ring * 0.5 * s;
          p = centred(a.tx + std::cos(angle) * d, a.ty + std::sin(angle) * d, e, s);
          done = free(p.box);
        }
      }
      if (!done) p = first;
    }
    placed.push_back(p.box);
    out[i] = p;
  }
  return out;
}

}  // namespace ndr
