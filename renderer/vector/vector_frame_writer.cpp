#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/core/srgb.h>
#include <ndrender/overlay/cairo_deleters.h>
#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/raster/depth_cue.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/vector/vector_frame_writer.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <system_error>

namespace ndr {

std::optional<VectorFormat> vector_format(ImageFormat format) {
  if (format == ImageFormat::kSvg) return VectorFormat::kSvg;
  if (format == ImageFormat::kPdf) return VectorFormat::kPdf;
  return std::nullopt;
}

namespace fs = std::filesystem;

namespace {

unsigned char to_byte(float unit) {
  return static_cast<unsigned char>(std::lround(std::clamp(unit, 0.0f, 1.0f) * 255.0f));
}

// The stroke's flat colour: the mean of its ends' premultiplied colours, written as its straight
// colour and an alpha. Over an opaque background the alpha is the one that makes a viewer's
// sRGB-encoded blend over the background give the rasteriser's linear one (for the colour's
// luminance Y over the background's Y_b, enc the sRGB encoding):
//   α' = (enc(Y_b + α·(Y − Y_b)) − enc(Y_b)) / (enc(Y) − enc(Y_b)),
// so a translucent stroke (opacity, the fade cue) shows the raster frame's tone alone and
// darkens or lightens where strokes cross, as in the raster frame (maths notes §16). Where the
// colour's luminance is the background's, the colour is composited over the background in linear
// light and written opaque. Over a background that is not opaque the alpha is the stroke's own.
void set_color(VectorPath& path, const Rgba& a, const Rgba& b, const Rgba& background) {
  Rgba m{0.5f * (a.r + b.r), 0.5f * (a.g + b.g), 0.5f * (a.b + b.b), 0.5f * (a.a + b.a)};
  if (m.a <= 0.0f) return;  // alpha stays 0: nothing to draw
  if (background.a >= 1.0f && m.a < 1.0f) {
    const float inv = 1.0f / m.a;
    const float y = luminance({m.r * inv, m.g * inv, m.b * inv});
    const float yb = luminance({background.r, background.g, background.b});
    const float span = srgb_encode(y) - srgb_encode(yb);
    if (std::abs(span) > 1e-3f) {
      const float alpha = (srgb_encode(yb + m.a * (y - yb)) - srgb_encode(yb)) / span;
      m = {m.r * inv * alpha, m.g * inv * alpha, m.b * inv * alpha, std::clamp(alpha, 0.0f, 1.0f)};
    } else {
      const float keep = 1.0f - m.a;
      m = {m.r + background.r * keep, m.g + background.g * keep, m.b + background.b * keep, 1.0f};
    }
  }
  if (m.a <= 0.0f) return;
  const float inv = 1.0f / m.a;
  path.r = to_byte(srgb_encode(m.r * inv));
  path.g = to_byte(srgb_encode(m.g * inv));
  path.b = to_byte(srgb_encode(m.b * inv));
  path.alpha = to_byte(m.a);
}

// A stroke's gradient: strokes whose shown colour changes by at most kFlatLevels (8-bit) between
// their ends stay flat; stops are added halfway between two until the viewer's linear
// interpolation is within kStopLevels of the exact colour, kStopDepth halvings at most.
constexpr int kFlatLevels = 32;
constexpr double kStopLevels = 1.0;
constexpr int kStopDepth = 4;  // at most 2⁴ + 1 = 17 stops

VectorPath::Stop stop_at(double t, const Rgba& premultiplied, const Rgba& background) {
  VectorPath p;
  set_color(p, premultiplied, premultiplied, background);
  return {t, p.r, p.g, p.b, p.alpha};
}

// How far apart two stops look, in 8-bit levels: their colours as shown over an opaque
// background, or their channels and alphas over one that is not.
double levels_apart(const VectorPath::Stop& p, const VectorPath::Stop& q, const Rgba& background) {
  if (background.a < 1.0f) {
    return std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b),
                     std::abs(p.alpha - q.alpha)});
  }
  const float bg[3] = {srgb_encode(background.r) * 255.0f, srgb_encode(background.g) * 255.0f,
                       srgb_encode(background.b) * 255.0f};
  const unsigned char pc[3] = {p.r, p.g, p.b}, qc[3] = {q.r, q.g, q.b};
  double apart = 0;
  for (int i = 0; i < 3; ++i) {
    const double shown_p = (p.alpha * pc[i] + (255 - p.alpha) * bg[i]) / 255.0;
    const double shown_q = (q.alpha * qc[i] + (255 - q.alpha) * bg[i]) / 255.0;
    apart = std::max(apart, std::abs(shown_p - shown_q));
  }
  return apart;
}

// Halfway between two stops, as the viewer interpolates.
VectorPath::Stop halfway(const VectorPath::Stop& p, const VectorPath::Stop& q) {
  const auto mid = [](unsigned char x, unsigned char y) {
    return static_cast<unsigned char>((x + y + 1) / 2);
  };
  return {0.5 * (p.t + q.t), mid(p.r, q.r), mid(p.g, q.g), mid(p.b, q.b), mid(p.alpha, q.alpha)};
}

// The stops strictly between p and q (by t), appended in order; color(t) is the exact colour.
template <class Color>
void add_stops_between(const VectorPath::Stop& p, const VectorPath::Stop& q, const Color& color,
                       const Rgba& background, int depth, std::vector<VectorPath::Stop>& out) {
  const double t = 0.5 * (p.t + q.t);
  const VectorPath::Stop exact = stop_at(t, color(t), background);
  if (depth >= kStopDepth || levels_apart(exact, halfway(p, q), background) <= kStopLevels) return;
  add_stops_between(p, exact, color, background, depth + 1, out);
  out.push_back(exact);
  add_stops_between(exact, q, color, background, depth + 1, out);
}

// The gradient of the stroke a–b over its part from t0 to t1 (clipped), or none when its colour
// is flat enough.
std::vector<VectorPath::Stop> stroke_gradient(const Rgba& a, const Rgba& b, double t0, double t1,
                                              const Rgba& background) {
  const auto color = [&](double u) {
    const float t = static_cast<float>(t0 + u * (t1 - t0));
    return Rgba{a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b),
                a.a + t * (b.a - a.a)};
  };
  const VectorPath::Stop first = stop_at(0, color(0), background);
  const VectorPath::Stop last = stop_at(1, color(1), background);
  if (levels_apart(first, last, background) <= kFlatLevels) return {};
  std::vector<VectorPath::Stop> stops{first};
  add_stops_between(first, last, color, background, 0, stops);
  stops.push_back(last);
  // A stop faded out entirely has no colour of its own: its neighbour's, so that the viewer's
  // interpolation towards it changes only the alpha.
  for (std::size_t i = 0; i < stops.size(); ++i) {
    if (stops[i].alpha != 0) continue;
    const VectorPath::Stop& n = i + 1 < stops.size() && stops[i + 1].alpha ? stops[i + 1]
                                : i > 0                                    ? stops[i - 1]
                                                                           : stops[i];
    stops[i].r = n.r, stops[i].g = n.g, stops[i].b = n.b;
  }
  return stops;
}

// Liang–Barsky: the part of a–b inside [x0, x1] × [y0, y1], or nullopt.
std::optional<VectorPath::Segment> clip_segment(VectorPath::Segment s, double x0, double y0,
                                                double x1, double y1) {
  if (!std::isfinite(s.ax) || !std::isfinite(s.ay) || !std::isfinite(s.bx) ||
      !std::isfinite(s.by)) {
    return std::nullopt;
  }
  const double dx = s.bx - s.ax, dy = s.by - s.ay;
  double t0 = 0, t1 = 1;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.ax - x0, x1 - s.ax, s.ay - y0, y1 - s.ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return std::nullopt;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return std::nullopt;
  }
  return VectorPath::Segment{s.ax + t0 * dx, s.ay + t0 * dy, s.ax + t1 * dx, s.ay + t1 * dy};
}

// The pixels a stroke can paint: its segment's box grown by half its width and a pixel of
// anti-aliasing.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  void include(const Box& o) {
    x0 = std::min(x0, o.x0);
    y0 = std::min(y0, o.y0);
    x1 = std::max(x1, o.x1);
    y1 = std::max(y1, o.y1);
  }
};

Box segment_box(const VectorPath::Segment& s, double width) {
  const double r = 0.5 * width + 1.0;
  return {std::min(s.ax, s.bx) - r, std::min(s.ay, s.by) - r, std::max(s.ax, s.bx) + r,
          std::max(s.ay, s.by) + r};
}

// How many paths back a stroke may join one (bounds the cost at kLookBack box tests a stroke).
constexpr std::size_t kLookBack = 64;

// Where cairo's stream callback writes: the atomic file (PDF), or a buffer (SVG, edited before it
// is written), with the first failure kept (an exception cannot cross cairo's C frames).
struct StreamTarget {
  AtomicFile* file = nullptr;
  std::string* buffer = nullptr;
  std::exception_ptr failure;
};

// cairo names the SVG's group after its surface's serial number in the process ("surface26"):
// the bytes of a frame would depend on how many frames the process drew before. Renamed to
// "surface1", as a lone frame's is.
void normalise_surface_id(std::string& svg) {
  constexpr std::string_view kOpen = "<g id=\"surface";
  const std::size_t at = svg.find(kOpen);
  if (at == std::string::npos) return;
  std::size_t end = at + kOpen.size();
  while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
  svg.replace(at + kOpen.size(), end - (at + kOpen.size()), "1");
}

extern "C" cairo_status_t write_to_target(void* closure, const unsigned char* data,
                                          unsigned int length) {
  auto* target = static_cast<StreamTarget*>(closure);
  if (target->failure) return CAIRO_STATUS_WRITE_ERROR;
  try {
    const std::string_view bytes(reinterpret_cast<const char*>(data), length);
    if (target->buffer) {
      target->buffer->append(bytes);
    } else {
      target->file->write(bytes);
    }
  } catch (...) {
    target->failure = std::current_exception();
    return CAIRO_STATUS_WRITE_ERROR;
  }
  return CAIRO_STATUS_SUCCESS;
}

void draw_paths(cairo_t* cr, const Scene& scene, const std::vector<VectorPath>& paths) {
  const ImageSettings& im = scene.image;
  const float background_alpha = std::clamp(im.background_alpha, 0.0f, 1.0f);
  if (background_alpha > 0.0f) {
    cairo_set_source_rgba(cr, to_byte(srgb_encode(im.background.r)) / 255.0,
                          to_byte(srgb_encode(im.background.g)) / 255.0,
                          to_byte(srgb_encode(im.background.b)) / 255.0, background_alpha);
    cairo_rectangle(cr, 0, 0, im.width, im.height);
    cairo_fill(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const VectorPath& path : paths) {
    if (!path.gradient.empty() && path.segments.size() == 1) {
      const VectorPath::Segment& s = path.segments[0];
      std::unique_ptr<cairo_pattern_t, CairoPatternDeleter> gradient(
          cairo_pattern_create_linear(s.ax, s.ay, s.bx, s.by));
      cairo_pattern_set_extend(gradient.get(), CAIRO_EXTEND_PAD);
      for (const VectorPath::Stop& stop : path.gradient)
        cairo_pattern_add_color_stop_rgba(gradient.get(), stop.t, stop.r / 255.0, stop.g / 255.0,
                                          stop.b / 255.0, stop.alpha / 255.0);
      cairo_set_source(cr, gradient.get());
    } else {
      cairo_set_source_rgba(cr, path.r / 255.0, path.g / 255.0, path.b / 255.0, path.alpha / 255.0);
    }
    if (!path.polygon.empty()) {
      cairo_move_to(cr, path.polygon[0].first, path.polygon[0].second);
      for (std::size_t i = 1; i < path.polygon.size(); ++i)
        cairo_line_to(cr, path.polygon[i].first, path.polygon[i].second);
      cairo_close_path(cr);
      cairo_fill(cr);
      continue;
    }
    cairo_set_line_width(cr, path.width);
    if (path.dash.dashed()) {
      const double pattern[2] = {path.dash.on, path.dash.off};
      cairo_set_dash(cr, pattern, 2, path.dash_offset);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    for (const VectorPath::Segment& s : path.segments) {
      cairo_move_to(cr, s.ax, s.ay);
      cairo_line_to(cr, s.bx, s.by);
    }
    cairo_stroke(cr);
  }
}

// A face of the frame for the vector file: its polygon (clipped to the grown picture), its flat
// colour and its mean depth.
struct VectorFace {
  VectorPath path;
  double depth = 0;
};

// The corners of `polygon` inside the rectangle [x0, x1] × [y0, y1] (Sutherland–Hodgman, one
// side at a time), so that cairo's fixed-point coordinates hold them.
std::vector<std::pair<double, double>> clip_polygon(const std::vector<PixelPoint>& polygon,
                                                    double x0, double y0, double x1, double y1) {
  std::vector<std::pair<double, double>> in, out;
  for (const PixelPoint& p : polygon) in.push_back({p.x, p.y});
  const auto side = [&](auto inside, auto cross) {
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto& p = in[i];
      const auto& q = in[(i + 1) % in.size()];
      if (inside(p)) out.push_back(p);
      if (inside(p) != inside(q)) out.push_back(cross(p, q));
    }
    std::swap(in, out);
  };
  const auto at_x = [](double x) {
    return [x](const auto& p, const auto& q) {
      const double t = (x - p.first) / (q.first - p.first);
      return std::pair<double, double>{x, p.second + t * (q.second - p.second)};
    };
  };
  const auto at_y = [](double y) {
    return [y](const auto& p, const auto& q) {
      const double t = (y - p.second) / (q.second - p.second);
      return std::pair<double, double>{p.first + t * (q.first - p.first), y};
    };
  };
  side([&](const auto& p) { return p.first >= x0; }, at_x(x0));
  side([&](const auto& p) { return p.first <= x1; }, at_x(x1));
  side([&](const auto& p) { return p.second >= y0; }, at_y(y0));
  side([&](const auto& p) { return p.second <= y1; }, at_y(y1));
  return in;
}

// Every drawn face of the frame, far to near by mean depth (ties in scene order).
std::vector<VectorFace> vector_faces(const DrawItems& items, DrawList& list) {
  const Scene& scene = items.scene();
  const Framing& framing = items.framing();
  std::vector<VectorFace> faces;
  const double grow = 2.0;
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const SceneObject& object = scene.objects[o];
    if (!object.draws_faces()) continue;
    const FacetCulling& culling = list.culling[o];
    const FaceShades& shades = list.shades[o];
    ObjectStyle style = object.style;
    style.opacity =
        std::clamp(style.opacity, 0.0f, 1.0f) * std::clamp(style.face_opacity, 0.0f, 1.0f);
    // Culling reads the whole object's facets: a sliced object's section is not culled.
    const bool culled = culling.facet_count() > 0 && !list.geometry.sectioned(o);
    for (std::size_t f = 0; f < list.geometry.mesh(o).faces.size(); ++f) {
      if (culled && !culling.face_drawn(f)) continue;
      list.geometry.face(scene, items.chain(), framing, o, f, list.polygon_scratch,
                         list.polygon_view, list.polygon_image, list.polygon);
      if (list.polygon.size() < 3) continue;
      double depth = 0;
      bool finite = true;
      for (const PixelPoint& p : list.polygon) {
        depth += p.depth;
        finite = finite && std::isfinite(p.x) && std::isfinite(p.y);
      }
      if (!finite) continue;
      depth /= static_cast<double>(list.polygon.size());
      VectorFace face;
      face.depth = depth;
      face.path.polygon = clip_polygon(list.polygon, -grow, -grow, scene.image.width + grow,
                                       scene.image.height + grow);
      if (face.path.polygon.size() < 3) continue;
      const LinearRgb& base = object.face_colors.empty() || list.geometry.sectioned(o)
                                  ? style.face_color
                                  : object.face_colors[f];
      Rgba c = depth_cued_color(base, style, framing.depth_fraction(depth));
      if (!shades.flat.empty() && style.face_shading != FaceShading::kNone) {
        const float shade = shades.flat[f];
        c.r *= shade, c.g *= shade, c.b *= shade;
      }
      if (!(c.a > 0.0f)) continue;
      face.path.r = to_byte(srgb_encode(c.r / c.a));
      face.path.g = to_byte(srgb_encode(c.g / c.a));
      face.path.b = to_byte(srgb_encode(c.b / c.a));
      face.path.alpha = to_byte(c.a);
      if (face.path.alpha == 0) continue;
      faces.push_back(std::move(face));
    }
  }
  std::stable_sort(faces.begin(), faces.end(),
                   [](const VectorFace& a, const VectorFace& b) { return a.depth > b.depth; });
  return faces;
}

double srgb_unit(float linear) { return to_byte(srgb_encode(linear)) / 255.0; }

// The overlay's marks over the strokes, with the rasteriser's layout (overlay_layout.h). Colours
// are sRGB-encoded; a colour bar is a linear gradient through 17 stops of its map.
void draw_overlay_marks(cairo_t* cr, const std::vector<OverlayMark>& marks) {
  for (const OverlayMark& m : marks) {
    if (!(m.alpha > 0)) continue;
    if (m.kind == OverlayMark::kColorBar) {
      cairo_pattern_t* gradient = cairo_pattern_create_linear(0, m.y + m.h, 0, m.y);
      constexpr int kStops = 17;
      for (int i = 0; i < kStops; ++i) {
        const double t = i / double(kStops - 1);
        const LinearRgb c = sample_color_map(m.map, t);
        cairo_pattern_add_color_stop_rgb(gradient, t, srgb_unit(c.r), srgb_unit(c.g),
                                         srgb_unit(c.b));
      }
      cairo_set_source(cr, gradient);
      cairo_pattern_destroy(gradient);
    } else {
      cairo_set_source_rgba(cr, srgb_unit(m.color.r), srgb_unit(m.color.g), srgb_unit(m.color.b),
                            m.alpha);
    }
    draw_overlay_mark(cr, m);
  }
}

}  // namespace

namespace {

// The paths of the frame in drawing order, as strokes are added: each joins an earlier path of its
// colour, width and dash when no path drawn since can touch it (their boxes, grown by their
// strokes' reach, do not meet its box): moving it back past paths it does not touch leaves the
// picture as it was.
class PathList {
 public:
  explicit PathList(const Scene& scene, const Rgba& background)
      : scene_(scene), background_(background) {}

  // A face: never joined to others, and no stroke after it joins a path before it (its box is
  // the whole picture).
  void add_face(VectorPath&& face) {
    paths_.push_back(std::move(face));
    boxes_.push_back({-1e300, -1e300, 1e300, 1e300});
  }

  void add_stroke(const StrokeEnd& a, const StrokeEnd& b, const CoverageProfile& profile,
                  const DashPattern& dash, double phase) {
    // The rasteriser's stroke is the band |s| ≤ h (quality 0: never thinner than a pixel).
    const double width = 2.0 * (profile.quality() == 0 ? std::max(profile.half_width(), 0.5f)
                                                       : profile.half_width());
    if (!(width > 0)) return;
    const double grow = width + 1.0;
    const auto s = clip_segment({a.x, a.y, b.x, b.y}, -grow, -grow, scene_.image.width + grow,
                                scene_.image.height + grow);
    if (!s) return;
    VectorPath candidate;
    set_color(candidate, a.color, b.color, background_);
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length > 0) {
      const double t0 = std::hypot(s->ax - a.x, s->ay - a.y) / length;
      const double t1 = std::hypot(s->bx - a.x, s->by - a.y) / length;
      candidate.gradient = stroke_gradient(a.color, b.color, t0, t1, background_);
    }
    if (candidate.alpha == 0 && candidate.gradient.empty()) return;  // invisible
    candidate.width = width;
    if (dash.dashed()) {
      candidate.dash = dash;
      candidate.dash_offset = phase + std::hypot(s->ax - a.x, s->ay - a.y);  // where s starts
    }
    const Box box = segment_box(*s, width);
    if (!candidate.gradient.empty()) {  // its own path: a gradient runs along one segment
      boxes_.push_back(box);
      candidate.segments.push_back(*s);
      paths_.push_back(std::move(candidate));
      return;
    }
    const std::size_t oldest = paths_.size() > kLookBack ? paths_.size() - kLookBack : 0;
    for (std::size_t i = paths_.size(); i-- > oldest;) {
      VectorPath& p = paths_[i];
      if (p.polygon.empty() && p.gradient.empty() && p.r == candidate.r && p.g == candidate.g &&
          p.b == candidate.b && p.alpha == candidate.alpha && p.width == candidate.width &&
          p.dash == candidate.dash && p.dash_offset == candidate.dash_offset) {
        p.segments.push_back(*s);
        boxes_[i].include(box);
        return;
      }
      if (boxes_[i].meets(box)) break;
    }
    boxes_.push_back(box);
    candidate.segments.push_back(*s);
    paths_.push_back(std::move(candidate));
  }

  std::vector<VectorPath> take() { return std::move(paths_); }

 private:
  const Scene& scene_;
  Rgba background_;
  std::vector<VectorPath> paths_;
  std::vector<Box> boxes_;  // per path: where its strokes can paint
};

}  // namespace

std::vector<VectorPath> vector_paths(const DrawItems& items, int frame, DrawList& list) {
  items.build(frame, list, DrawItems::DrawOrder::kDepth, 1, DrawItems::Dashes::kPatterns);
  PathList paths(items.scene(), items.background());
  std::vector<VectorFace> faces = vector_faces(items, list);
  std::size_t next_face = 0;
  // The faces farther than `depth` go before the next stroke.
  const auto faces_beyond = [&](double depth) {
    for (; next_face < faces.size() && faces[next_face].depth > depth; ++next_face)
      paths.add_face(std::move(faces[next_face].path));
  };
  // Hidden edges' pieces (hidden: dashed) show through the faces: they go after all of them.
  struct Deferred {
    StrokeEnd a, b;
    const CoverageProfile* profile;
    const EdgePiece* piece;
  };
  std::vector<Deferred> on_top;
  list.for_each_stroke([&](DrawList::StrokeKind kind, std::size_t index, const StrokeEnd& a,
                           const StrokeEnd& b, const CoverageProfile& profile) {
    const EdgePiece* piece = kind == DrawList::StrokeKind::kItem ? list.piece_at(index) : nullptr;
    if (piece && piece->hidden) {
      on_top.push_back({a, b, &profile, piece});
      return;
    }
    if (kind == DrawList::StrokeKind::kItem && !faces.empty())
      faces_beyond(list.draw_order[index].first);
    paths.add_stroke(a, b, profile, piece ? items.dash(*piece) : DashPattern{},
                     piece ? piece->phase : 0.0);
  });
  faces_beyond(-std::numeric_limits<double>::infinity());
  for (const Deferred& d : on_top)
    paths.add_stroke(d.a, d.b, *d.profile, items.dash(*d.piece), d.piece->phase);
  return paths.take();
}

void write_vector_frame(const DrawItems& items, int frame, DrawList& list, const fs::path& target,
                        VectorFormat format) {
  const std::vector<VectorPath> paths = vector_paths(items, frame, list);
  const std::vector<OverlayMark> marks = overlay_marks(list, frame);
  const Scene& scene = items.scene();
  AtomicFile file(target);
  std::string svg;
  StreamTarget stream{&file, format == VectorFormat::kSvg ? &svg : nullptr, nullptr};
  std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter> surface(
      format == VectorFormat::kSvg
          ? cairo_svg_surface_create_for_stream(write_to_target, &stream, scene.image.width,
                                                scene.image.height)
          : cairo_pdf_surface_create_for_stream(write_to_target, &stream, scene.image.width,
                                                scene.image.height));
  if (format == VectorFormat::kSvg) {
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  } else {
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "ndrender");
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE,
                                   "2000-01-01T00:00:00Z");
  }
  {
    std::unique_ptr<cairo_t, CairoContextDeleter> cr(cairo_create(surface.get()));
    draw_paths(cr.get(), scene, paths);
    draw_overlay_marks(cr.get(), marks);
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS) {
      throw OutputError(target.string(), std::string("drawing failed: ") +
                                             cairo_status_to_string(cairo_status(cr.get())));
    }
  }
  cairo_surface_finish(surface.get());  // the SVG surface writes everything here
  if (stream.failure) std::rethrow_exception(stream.failure);
  if (const cairo_status_t status = cairo_surface_status(surface.get());
      status != CAIRO_STATUS_SUCCESS) {
    throw OutputError(target.string(),
                      std::string("write failed: ") + cairo_status_to_string(status));
  }
  surface.reset();
  if (format == VectorFormat::kSvg) {
    normalise_surface_id(svg);
    file.write(svg);
  }
  file.commit();
}

bool vector_frame_is_complete(const fs::path& path, VectorFormat format) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  constexpr std::streamoff kTail = 32;
  if (size <= 0) return false;
  in.seekg(std::max<std::streamoff>(0, size - kTail));
  std::string tail(static_cast<std::size_t>(std::min(size, kTail)), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  if (!in) return false;
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  const std::string_view trailer = format == VectorFormat::kSvg ? "</svg>" : "%%EOF";
  return tail.size() >= trailer.size() && tail.ends_with(trailer);
}

}  // namespace ndr
