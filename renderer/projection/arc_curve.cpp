#include <ndrender/projection/arc_curve.h>

#include <cmath>

namespace ndr {
namespace {

struct Arc {
  const ProjectionChain& chain;
  const Framing& framing;
  const Eigen::Ref<const Eigen::VectorXd>& a;
  const Eigen::Ref<const Eigen::VectorXd>& b;
  const ArcOptions& options;
  std::vector<double>& scratch;
  std::vector<PixelSegment>& out;

  std::optional<PixelPoint> at(double s) const {
    return arc_point(chain, framing, a, b, s, scratch);
  }

  void piece(double s0, const std::optional<PixelPoint>& p0, double s1,
             const std::optional<PixelPoint>& p1, int depth) const {
    const double sm = 0.5 * (s0 + s1);
    if (depth >= options.max_depth) {
      if (p0 && p1) out.push_back({*p0, *p1});
      return;
    }
    const std::optional<PixelPoint> pm = at(sm);
    if (p0 && p1 && pm) {
      const double dx = pm->x - 0.5 * (p0->x + p1->x), dy = pm->y - 0.5 * (p0->y + p1->y);
      if (dx * dx + dy * dy <= options.split_px * options.split_px) {
        out.push_back({*p0, *p1});
        return;
      }
    } else if (!p0 && !p1 && !pm) {
      return;  // a gap: an arc wholly near the pole has no image
    }
    piece(s0, p0, sm, pm, depth + 1);
    piece(sm, pm, s1, p1, depth + 1);
  }
};

}  // namespace

std::optional<PixelPoint> arc_point(const ProjectionChain& chain, const Framing& framing,
                                    const Eigen::Ref<const Eigen::VectorXd>& a,
                                    const Eigen::Ref<const Eigen::VectorXd>& b, double s,
                                    std::vector<double>& scratch) {
  const int n = chain.dim();
  scratch.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) scratch[k] = a[k] + s * (b[k] - a[k]);
  const auto p = chain.project_in_place(scratch);  // onto the sphere, then the chain
  if (!p) return std::nullopt;
  const Eigen::Vector2d px = framing.pixel_from_image(p->image);
  return PixelPoint{px.x(), px.y(), p->depth};
}

void arc_pieces(const ProjectionChain& chain, const Framing& framing,
                const Eigen::Ref<const Eigen::VectorXd>& a,
                const Eigen::Ref<const Eigen::VectorXd>& b, const ArcOptions& options,
                std::vector<double>& scratch, std::vector<PixelSegment>& out) {
  const Arc arc{chain, framing, a, b, options, scratch, out};
  // Always halve once: a chord's midpoint test alone could miss an arc whose middle happens to
  // image near the chord's middle (a near-full circle about the eye's axis).
  const std::optional<PixelPoint> p0 = arc.at(0), p1 = arc.at(1), pm = arc.at(0.5);
  if (!p0 && !p1 && !pm) return;
  arc.piece(0.0, p0, 0.5, pm, 1);
  arc.piece(0.5, pm, 1.0, p1, 1);
}

}  // namespace ndr
