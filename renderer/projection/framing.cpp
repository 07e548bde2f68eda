#include <ndrender/projection/framing.h>
#include <ndrender/projection/mesh_projection.h>
#include <ndrender/projection/view_transform.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ndr {

float Framing::depth_fraction(double depth) const {
  // A flat depth range (a 2-D scene, or everything at one depth): no cue at all.
  if (!(depth_far > depth_near)) return 0.0f;
  return static_cast<float>(std::clamp((depth - depth_near) / (depth_far - depth_near), 0.0, 1.0));
}

double widest_stroke_px(const Scene& scene) {
  double widest = 0;
  for (const SceneObject& object : scene.objects) {
    widest =
        std::max({widest, 0.5 * object.style.edge_width_px, double(object.style.vertex_radius_px)});
    for (const Trail& trail : object.trails) widest = std::max(widest, double(trail.dot_radius_px));
  }
  return widest;
}

std::vector<int> framing_sample_frames(const Scene& scene, const FramingOptions& options) {
  const int frames = std::max(1, scene.animation.frame_count);
  double work_per_frame = 0;
  for (const SceneObject& object : scene.objects) {
    work_per_frame += double(object.mesh.vertices.cols()) * scene.dim * scene.dim;
  }
  int samples = frames;
  if (work_per_frame * frames > options.work_budget) {
    samples = std::clamp(static_cast<int>(options.work_budget / std::max(work_per_frame, 1.0)), 2,
                         frames);
  }
  std::vector<int> out;
  out.reserve(samples);
  for (int s = 0; s < samples; ++s) {
    // Evenly spaced, first and last included; with samples == frames this is every frame.
    const int frame =
        samples == 1 ? 0 : static_cast<int>(std::lround(double(s) * (frames - 1) / (samples - 1)));
    if (out.empty() || out.back() != frame) out.push_back(frame);
  }
  return out;
}

namespace {

// The most edges whose arc midpoints a stereographic fit adds (n doubles each).
constexpr Eigen::Index kMaxFittedMidpoints = 1 << 22;

// Per object, the points the fit takes besides its vertices, in its own frame: the Schlegel
// object's facet vertices (instead of all its vertices), and under a stereographic camera the
// midpoints of the edges, whose radial images are the middles of the arcs (arc_curve.h).
std::vector<Eigen::MatrixXd> fitted_points(const Scene& scene, const ProjectionChain& chain) {
  std::vector<Eigen::MatrixXd> out(scene.objects.size());
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const WireMesh& mesh = scene.objects[o].mesh;
    if (scene.camera.schlegel && scene.camera.schlegel->object == static_cast<int>(o)) {
      const auto& facet = scene.camera.schlegel->facet_vertices;
      out[o].resize(mesh.vertices.rows(), static_cast<Eigen::Index>(facet.size()));
      for (std::size_t i = 0; i < facet.size(); ++i)
        out[o].col(static_cast<Eigen::Index>(i)) = mesh.vertices.col(facet[i]);
    } else if (chain.stereographic() &&
               static_cast<Eigen::Index>(mesh.edges.size()) <= kMaxFittedMidpoints) {
      out[o].resize(mesh.vertices.rows(), static_cast<Eigen::Index>(mesh.edges.size()));
      for (std::size_t e = 0; e < mesh.edges.size(); ++e)
        out[o].col(static_cast<Eigen::Index>(e)) =
            0.5 * (mesh.vertices.col(mesh.edges[e][0]) + mesh.vertices.col(mesh.edges[e][1]));
    }
  }
  return out;
}

}  // namespace

Framing fit_framing(const Scene& scene, const ProjectionChain& chain,
                    const FramingOptions& options) {
  Framing framing;
  framing.width = scene.image.width;
  framing.height = scene.image.height;

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Bounds {
    Eigen::Vector2d lo{kInf, kInf}, hi{-kInf, -kInf};
    double depth_lo = kInf, depth_hi = -kInf;
    void add(const Eigen::Vector2d& image_lo, const Eigen::Vector2d& image_hi, double near,
             double far) {
      lo = lo.cwiseMin(image_lo);
      hi = hi.cwiseMax(image_hi);
      depth_lo = std::min(depth_lo, near);
      depth_hi = std::max(depth_hi, far);
    }
  };
  // Min and max pick one of their arguments, so bounds kept per block and combined in block order
  // are those of the one loop over every vertex, to the bit (and whatever the threads).
  Bounds all;
  std::vector<Bounds> blocks;
  const std::vector<Eigen::MatrixXd> extra = fitted_points(scene, chain);
  for (int frame : framing_sample_frames(scene, options)) {
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      const SceneObject& object = scene.objects[o];
      const AffineMap map = view_from_object(scene, object, frame);
      const bool schlegel = scene.camera.schlegel && scene.camera.schlegel->object == int(o);
      for (const Eigen::MatrixXd* points :
           {schlegel ? &extra[o] : &object.mesh.vertices, schlegel ? nullptr : &extra[o]}) {
        if (!points || points->cols() == 0) continue;
        blocks.assign(projection_blocks(points->cols()), Bounds{});
        project_vertex_blocks(
            chain, map, *points, options.threads,
            [&](std::size_t b, Eigen::Index, const std::optional<ProjectedPoint>& p) {
              if (!p) return;  // behind an eye: it has no place in the picture to fit
              blocks[b].add(p->image, p->image, p->depth, p->depth);
            });
        for (const Bounds& b : blocks) all.add(b.lo, b.hi, b.depth_lo, b.depth_hi);
      }
    }
  }
  const Eigen::Vector2d lo = all.lo, hi = all.hi;
  const double depth_lo = all.depth_lo, depth_hi = all.depth_hi;
  const bool any_visible = lo.x() <= hi.x();
  if (any_visible) {
    framing.depth_near = depth_lo;
    framing.depth_far = depth_hi;
  }

  if (scene.camera.scale) {
    framing.scale = *scene.camera.scale;
    framing.centre = Eigen::Vector2d::Zero();
    return framing;
  }
  if (!any_visible) return framing;  // nothing in front of the eyes: any framing shows the same

  const double margin_px = scene.camera.margin * std::min(framing.width, framing.height);
  const double pad_px = margin_px + widest_stroke_px(scene) + 1.0;  // +1: the filter's reach
  const double room_x = std::max(1.0, framing.width - 2 * pad_px);
  const double room_y = std::max(1.0, framing.height - 2 * pad_px);
  const Eigen::Vector2d extent = hi - lo;
  framing.centre = 0.5 * (lo + hi);
  // Zero extent along an axis (a point, or a segment along the other axis) puts no limit on it.
  // A single point gets scale 1: any scale shows it the same.
  double scale = kInf;
  if (extent.x() > 0) scale = std::min(scale, room_x / extent.x());
  if (extent.y() > 0) scale = std::min(scale, room_y / extent.y());
  framing.scale = std::isfinite(scale) ? scale : 1.0;
  return framing;
}

}  // namespace ndr
