#include <cairo.h>
#include <ndrender/core/number_text.h>
#include <ndrender/core/srgb.h>
#include <ndrender/overlay/arrow_marks.h>
#include <ndrender/overlay/cairo_deleters.h>
#include <ndrender/overlay/latex_typesetter.h>
#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/overlay/text_font.h>
#include <ndrender/projection/view_transform.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/latex_text.h>
#include <ndrender/scene/overlay_builder.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace ndr {

namespace {

// Measures text with the overlay's font (a 1×1 surface: only the metrics are used).
class TextMeasure {
 public:
  TextMeasure() {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
    cr_.reset(cairo_create(surface));
    cairo_surface_destroy(surface);  // the context keeps it
  }
  // Advance width, ascent and descent of `text` at `size` px.
  struct Extent {
    double width = 0, ascent = 0, descent = 0;
    double height() const { return ascent + descent; }
  };
  Extent measure(const std::string& text, double size, const std::string& family) {
    set_overlay_font(cr_.get(), size, family);
    cairo_font_extents_t fe;
    cairo_font_extents(cr_.get(), &fe);
    cairo_text_extents_t te;
    cairo_text_extents(cr_.get(), text.c_str(), &te);
    return {te.x_advance, fe.ascent, fe.descent};
  }

 private:
  std::unique_ptr<cairo_t, CairoContextDeleter> cr_;
};

PixelRect clipped_box(double x0, double y0, double x1, double y1, int width, int height) {
  const auto clamp_x = [&](double v) {
    return static_cast<int>(std::clamp(v, 0.0, double(width)));
  };
  const auto clamp_y = [&](double v) {
    return static_cast<int>(std::clamp(v, 0.0, double(height)));
  };
  if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1)))
    return {};
  return {clamp_x(std::floor(x0) - 1), clamp_y(std::floor(y0) - 1), clamp_x(std::ceil(x1) + 1),
          clamp_y(std::ceil(y1) + 1)};
}

class Layout {
 public:
  Layout(const DrawList& list, int frame)
      : items_(*list.items),
        scene_(items_.scene()),
        frame_(frame),
        list_(list),
        k_(scene_.overlay.pixel_scale),
        s_(overlay_font_size(scene_)),
        margin_(scene_.overlay.margin > 0 ? scene_.overlay.margin * k_ : 0.75 * s_),
        color_(overlay_text_color(scene_)) {}

  OverlayFrame frame() {
    const Overlay& ov = scene_.overlay;
    const bool placing = needs_placer();
    if (placing) collect_obstacles();
    std::vector<OverlayMark> axes_m, legend_m, bar_m, title_m, counter_m;
    if (ov.axes) axes_m = group([&] { axes(*ov.axes); }, ov.axes->place.z);
    if (ov.color_bar) bar_m = group([&] { color_bar(*ov.color_bar); }, ov.color_bar->place.z);
    if (ov.title) {
      const OverlayTitle& t = *ov.title;
      title_m = group([&] { anchored_text(t.text, t.place, 1.3); }, t.place.z);
    }
    if (ov.counter)
      counter_m = group(
          [&] { anchored_text(overlay_counter_text(scene_, frame_), ov.counter->place, 1.0); },
          ov.counter->place.z);
    // The legend last: "best" keeps off the other items.
    for (const auto* g : {&axes_m, &bar_m, &title_m, &counter_m})
      for (const OverlayMark& m : *g) items_boxes_.push_back(m.box);
    if (ov.legend) legend_m = group([&] { legend(*ov.legend); }, ov.legend->place.z);
    if (placing)
      for (const auto* g : {&axes_m, &legend_m, &bar_m, &title_m, &counter_m})
        for (const OverlayMark& m : *g) placer_->add_box(box_of(m.box));
    std::vector<OverlayMark> arrows_m = group([&] { arrows(); }, 0, false);
    std::vector<OverlayMark> labels_m = group([&] { labels(); }, 0, false);
    OverlayFrame out;
    for (auto* g : {&arrows_m, &labels_m, &axes_m, &legend_m, &bar_m, &title_m, &counter_m})
      out.marks.insert(out.marks.end(), std::make_move_iterator(g->begin()),
                       std::make_move_iterator(g->end()));
    std::stable_sort(out.marks.begin(), out.marks.end(),
                     [](const OverlayMark& a, const OverlayMark& b) { return a.z < b.z; });
    out.labels = std::move(label_boxes_);
    return out;
  }

 private:
  using Extent = TextMeasure::Extent;

  // The marks fn() makes, each given z (when `set_z`).
  template <class Fn>
  std::vector<OverlayMark> group(Fn&& fn, float z, bool set_z = true) {
    std::vector<OverlayMark> saved = std::move(marks_);
    marks_.clear();
    fn();
    std::vector<OverlayMark> out = std::move(marks_);
    marks_ = std::move(saved);
    if (set_z)
      for (OverlayMark& m : out) m.z = z;
    return out;
  }
  static LabelBox box_of(const PixelRect& r) {
    return {double(r.x0), double(r.y0), double(r.x1), double(r.y1)};
  }

  bool needs_placer() const {
    if (scene_.overlay.legend && scene_.overlay.legend->best) return true;
    for (const SceneObject& o : scene_.objects)
      if (!o.labels.empty() || !o.arrows.empty()) return true;
    return false;
  }
  // Every drawn vertex dot and edge of the frame, for the labels and the legend's "best".
  void collect_obstacles() {
    placer_.emplace(width(), height(), 1.5 * s_);
    std::vector<double> scratch;
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
      const SceneObject& object = scene_.objects[o];
      const auto vertices = list_.geometry.vertices(static_cast<int>(o));
      for (std::size_t v = 0; v < vertices.size(); ++v) {
        if (!vertices[v].visible) continue;
        const double r = object.vertex_radii_px.empty() ? object.style.vertex_radius_px
                                                        : object.vertex_radii_px[v];
        if (r > 0) placer_->add_dot(vertices[v].point.x, vertices[v].point.y, r);
      }
      if (!(object.style.edge_width_px > 0)) continue;
      const WireMesh& mesh = list_.geometry.mesh(static_cast<int>(o));
      for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
        const auto seg = list_.geometry.edge(scene_, items_.chain(), items_.framing(),
                                             static_cast<int>(o), e, scratch);
        if (seg) placer_->add_stroke(seg->a.x, seg->a.y, seg->b.x, seg->b.y);
      }
    }
  }

  int width() const { return scene_.image.width; }
  int height() const { return scene_.image.height; }
  double size_of(const OverlayPlacement& p, double relative) const {
    return p.size > 0 ? p.size * k_ : relative * s_;
  }

  // The top-left corner of a w × h box placed by `p`.
  std::pair<double, double> place(const OverlayPlacement& p, double w, double h) const {
    const int a = static_cast<int>(p.anchor);
    const int col = a % 3, row = a / 3;
    const double x = col == 0 ? margin_ : col == 1 ? 0.5 * (width() - w) : width() - margin_ - w;
    const double y = row == 0 ? margin_ : row == 1 ? 0.5 * (height() - h) : height() - margin_ - h;
    return {x + p.dx * k_, y + p.dy * k_};
  }

  // The text's logical extent: LaTeX's box (scaled from its 10 pt), or the font's.
  Extent extent(const std::string& t, double size) {
    if (!is_latex_text(t, scene_.overlay.latex))
      return measure_.measure(plain_text(t, scene_.overlay.latex), size, scene_.overlay.font);
    const LatexPaths& p = *latex(t);
    const double k = size / 10;
    return {k * p.width, k * p.height, k * p.depth};
  }
  std::shared_ptr<const LatexPaths> latex(const std::string& t) const {
    const std::string& preamble = scene_.overlay.latex_preamble;
    for (const LatexSource& source : scene_.overlay.latex_texts)
      if (source.text == t) return latex_paths({t, source.where, source.what}, preamble);
    for (const LatexSource& source : scene_.overlay.latex_texts)  // a frame's counter
      if (source.counter) return latex_paths({t, source.where, source.what}, preamble);
    return latex_paths({t, {}, "the text"}, preamble);
  }

  void text(const std::string& t, double x, double baseline, double size, const Extent& e,
            const LinearRgb& color, bool halo = false) {
    if (t.empty()) return;
    OverlayMark m;
    m.x = x;
    m.y = baseline;
    m.size = size;
    m.font = scene_.overlay.font;
    const double reach = halo ? 0.2 * size : 0.0;
    m.box = clipped_box(x - 0.2 * size - reach, baseline - e.ascent - reach,
                        x + e.width + 0.2 * size + reach, baseline + e.descent + reach, width(),
                        height());
    if (is_latex_text(t, scene_.overlay.latex)) {
      m.latex = latex(t);
      const LatexPaths& p = *m.latex;
      const double k = size / 10;  // px per pt (latex_paths.h)
      m.box =
          clipped_box(x + k * std::min(0.0, p.ink_x0) - reach - 1,
                      baseline + k * std::min(-p.height, p.ink_y0) - reach - 1,
                      x + k * std::max(p.width, p.ink_x1) + reach + 1,
                      baseline + k * std::max(p.depth, p.ink_y1) + reach + 1, width(), height());
    } else {
      m.text = plain_text(t, scene_.overlay.latex);
    }
    if (halo) {
      OverlayMark h = m;
      h.kind = m.latex ? OverlayMark::kLatexHalo : OverlayMark::kTextHalo;
      h.color = scene_.image.background;
      h.alpha = std::clamp(scene_.image.background_alpha, 0.0f, 1.0f);
      h.size = size;
      if (h.alpha > 0) marks_.push_back(std::move(h));
    }
    m.kind = m.latex ? OverlayMark::kLatex : OverlayMark::kText;
    m.color = color;
    marks_.push_back(std::move(m));
  }
  void anchored_text(const std::string& t, const OverlayPlacement& p, double relative) {
    double size = size_of(p, relative);
    Extent e = extent(t, size);
    // Wider than the picture within its margins (a long title on a thumbnail): smaller, to fit.
    const double room = width() - 2 * margin_;
    if (e.width > room && room > 0) {
      size *= room / e.width;
      e = extent(t, size);
    }
    const auto [x, y] = place(p, e.width, e.height());
    text(t, x, y + e.ascent, size, e, color_);
  }

  // One label placed (label_placement.h), as its leader, halo and text, and its box recorded.
  void place_label(LabelPlacer::Label l, const std::string& label_text, float z,
                   OverlayLabelBox record, std::vector<OverlayMark>& halos,
                   std::vector<OverlayMark>& texts) {
    l.extent = to_text_extent(extent(label_text, l.size));
    const LabelPlacement p = placer_->place(l);
    if (p.leader) {
      OverlayMark leader;
      leader.kind = OverlayMark::kLines;
      leader.color = color_;
      leader.size = std::max(1.0, 0.06 * s_);
      leader.segments.push_back({p.lx0, p.ly0, p.lx1, p.ly1});
      leader.box =
          clipped_box(std::min(p.lx0, p.lx1) - 2, std::min(p.ly0, p.ly1) - 2,
                      std::max(p.lx0, p.lx1) + 2, std::max(p.ly0, p.ly1) + 2, width(), height());
      leader.z = z;
      halos.push_back(std::move(leader));
    }
    const std::size_t first = marks_.size();
    text(label_text, p.x, p.baseline, l.size, extent(label_text, l.size), color_, true);
    for (std::size_t i = first; i < marks_.size(); ++i) {
      OverlayMark& m = marks_[i];
      m.z = z;
      if (m.kind == OverlayMark::kTextHalo || m.kind == OverlayMark::kLatexHalo) {
        add_trail_holes(m);
        halos.push_back(std::move(m));
      } else {
        texts.push_back(std::move(m));
      }
    }
    marks_.resize(first);
    record.text = label_text;
    record.box = p.box;
    label_boxes_.push_back(std::move(record));
  }

  // The trail dots under a halo, which it leaves undrawn.
  void add_trail_holes(OverlayMark& halo) const {
    const PixelRect& b = halo.box;
    for (const TrailDot& dot : list_.trail_dots) {
      const double r = dot.profile ? dot.profile->reach() : 1.0;
      const double x = dot.centre.x, y = dot.centre.y;
      if (x + r < b.x0 || x - r > b.x1 || y + r < b.y0 || y - r > b.y1) continue;
      halo.holes.push_back({x, y, r});
    }
  }

  // Every label: leaders and halos first, then the texts (so no halo covers a label's text).
  void labels() {
    const double size = 0.85 * s_;
    std::vector<OverlayMark> halos, texts;
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
      const SceneObject& object = scene_.objects[o];
      const auto vertices = list_.geometry.vertices(static_cast<int>(o));
      for (std::size_t i = 0; i < object.labels.size(); ++i) {
        const VertexLabel& label = object.labels[i];
        if (label.vertex >= vertices.size() || !vertices[label.vertex].visible) continue;
        const PixelPoint& p = vertices[label.vertex].point;
        LabelPlacer::Label l;
        l.x = p.x;
        l.y = p.y;
        l.radius = object.vertex_radii_px.empty() ? object.style.vertex_radius_px
                                                  : object.vertex_radii_px[label.vertex];
        l.size = size;
        l.fixed = label.fixed || scene_.overlay.fixed_labels;
        l.side = label.fixed ? label.side : Anchor::kTopRight;
        l.dx = label.dx * k_;
        l.dy = label.dy * k_;
        place_label(l, label.text, label.z,
                    {OverlayLabelBox::kVertex, static_cast<int>(o), static_cast<int>(i), {}, {}},
                    halos, texts);
      }
    }
    for (const FrameArrow& a : arrows_) {
      const ObjectArrow& arrow = scene_.objects[a.object].arrows[a.index];
      if (arrow.label.empty()) continue;
      LabelPlacer::Label l;
      l.x = a.bx;
      l.y = a.by;
      l.radius = 0.5 * a.head_length;
      l.size = size;
      l.fixed = scene_.overlay.fixed_labels;
      place_label(l, arrow.label, a.z, {OverlayLabelBox::kArrow, a.object, a.index, {}, {}}, halos,
                  texts);
    }
    for (auto* g : {&halos, &texts})
      marks_.insert(marks_.end(), std::make_move_iterator(g->begin()),
                    std::make_move_iterator(g->end()));
  }

  // The arrows' marks; their shafts and heads become obstacles for the labels.
  void arrows() {
    arrows_ = frame_arrows(list_, frame_, color_);
    for (const FrameArrow& a : arrows_) {
      append_arrow_marks(a, width(), height(), marks_);
      if (placer_) {
        placer_->add_stroke(a.ax, a.ay, a.bx, a.by);
        placer_->add_dot(a.bx, a.by, 0.5 * a.head_length);
      }
    }
  }

  static TextExtent to_text_extent(const Extent& e) { return {e.width, e.ascent, e.descent}; }

  void axes(const OverlayAxes& a) {
    const int n = scene_.dim;
    if (a.object < 0 || a.object >= static_cast<int>(scene_.objects.size())) return;
    const SceneObject& object = scene_.objects[a.object];
    const double t = frame_;
    const Pose world = object.motion.at(t, n);
    const Pose camera = world_from_camera(scene_, t);
    const Eigen::MatrixXd view_rotation = camera.rotation.transpose() * world.rotation;
    const Eigen::VectorXd origin =
        camera.rotation.transpose() * (world.translation - camera.translation);
    const auto centre = items_.chain().project(origin);
    if (!centre) return;
    const Eigen::Vector2d c = items_.framing().pixel_from_image(centre->image);
    constexpr double kStep = 1e-3;
    std::vector<Eigen::Vector2d> d(static_cast<std::size_t>(n), Eigen::Vector2d::Zero());
    double longest = 0;
    for (int i = 0; i < n; ++i) {
      const auto tip = items_.chain().project(origin + kStep * view_rotation.col(i));
      if (!tip) continue;
      d[i] = items_.framing().pixel_from_image(tip->image) - c;
      longest = std::max(longest, d[i].norm());
    }
    if (!(longest > 0) || !std::isfinite(longest)) return;
    const double length = a.length > 0 ? a.length * k_ : 3.0 * s_;
    const double size = size_of(a.place, 0.85);
    const double room = 1.4 * size;  // around the arrows, for the labels
    const double side = 2 * (length + room);
    const auto [x0, y0] = place(a.place, side, side);
    const double cx = x0 + 0.5 * side, cy = y0 + 0.5 * side;
    OverlayMark lines;
    lines.kind = OverlayMark::kLines;
    lines.color = color_;
    lines.size = std::max(1.0, 0.11 * s_);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d v = d[i] * (length / longest);
      lines.segments.push_back({cx, cy, cx + v.x(), cy + v.y()});
    }
    lines.box = clipped_box(cx - length - lines.size, cy - length - lines.size,
                            cx + length + lines.size, cy + length + lines.size, width(), height());
    marks_.push_back(std::move(lines));
    std::vector<AxisLabel> axis_labels;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d v = d[i] * (length / longest);
      const double len = v.norm();
      const Eigen::Vector2d u = len > 1e-9 ? Eigen::Vector2d(v / len) : Eigen::Vector2d(0, 1);
      axis_labels.push_back({cx + v.x(), cy + v.y(), u.x(), u.y(), len, a.names[i]});
    }
    const auto placed = place_axis_labels(
        axis_labels, size, width(), height(),
        [&](const std::string& t, double sz) { return to_text_extent(extent(t, sz)); });
    for (int i = 0; i < n; ++i) {
      const LabelPlacement& p = placed[i];
      text(a.names[i], p.x, p.baseline, p.size, extent(a.names[i], p.size), color_);
      label_boxes_.push_back({OverlayLabelBox::kAxis, a.object, i, a.names[i], p.box});
    }
  }

  // The legend: `columns` columns filled top to bottom, in the legend's order.
  void legend(const OverlayLegend& l) {
    const std::vector<LegendEntry> all = legend_entries(scene_);
    std::vector<LegendEntry> entries;
    for (const int i : l.order) entries.push_back(all[static_cast<std::size_t>(i)]);
    if (entries.empty()) return;
    const double size = size_of(l.place, 0.9);
    const double row = 1.35 * size, swatch = 0.7 * size, gap = 0.45 * size;
    const std::size_t columns = static_cast<std::size_t>(std::max(1, l.columns));
    const std::size_t rows = (entries.size() + columns - 1) / columns;
    std::vector<Extent> extents;
    std::vector<double> column_x(1, 0.0);
    double widest = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      extents.push_back(extent(entries[i].text, size));
      widest = std::max(widest, extents.back().width);
      if ((i + 1) % rows == 0 || i + 1 == entries.size()) {
        column_x.push_back(column_x.back() + swatch + gap + widest + 1.2 * size);
        widest = 0;
      }
    }
    const double w = column_x.back() - 1.2 * size, h = row * static_cast<double>(rows);
    OverlayPlacement where = l.place;
    if (l.best) where.anchor = best_corner(w, h, where);
    const auto [x0, y0] = place(where, w, h);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const double left = x0 + column_x[i / rows];
      const double top = y0 + row * static_cast<double>(i % rows);
      const Extent& e = extents[i];
      const double baseline = top + 0.5 * row + 0.5 * e.height() - e.descent;
      OverlayMark box;
      box.kind = OverlayMark::kRect;
      box.color = entries[i].color;
      box.x = left;
      box.y = top + 0.5 * (row - swatch);
      box.w = box.h = swatch;
      box.box = clipped_box(box.x, box.y, box.x + swatch, box.y + swatch, width(), height());
      marks_.push_back(std::move(box));
      text(entries[i].text, left + swatch + gap, baseline, size, e, color_);
    }
  }

  // "best": of the four corners, the first (top-right, top-left, bottom-right, bottom-left) whose
  // w × h box meets the fewest other overlay items (title, counter, axis glyph, colour bar), then
  // covers the fewest dots and edges.
  Anchor best_corner(double w, double h, OverlayPlacement p) {
    Anchor best = Anchor::kTopRight;
    double fewest = INFINITY;
    for (const Anchor a :
         {Anchor::kTopRight, Anchor::kTopLeft, Anchor::kBottomRight, Anchor::kBottomLeft}) {
      p.anchor = a;
      const std::pair<double, double> corner = place(p, w, h);
      const double x = corner.first, y = corner.second;
      const auto meets = [&](const PixelRect& r) {
        return r.x0 < x + w && x < r.x1 && r.y0 < y + h && y < r.y1;
      };
      const double items = double(std::count_if(items_boxes_.begin(), items_boxes_.end(), meets));
      const double n = 1e9 * items + placer_->clutter({x, y, x + w, y + h});
      if (n < fewest) {
        fewest = n;
        best = a;
      }
    }
    return best;
  }

  void color_bar(const OverlayColorBar& b) {
    const ColorKey& key = scene_.objects[b.object].color_key;
    if (!key.map) return;
    const double size = size_of(b.place, 0.8);
    const double bar_w = 0.8 * s_;
    const double length = b.length > 0 ? b.length * k_ : 0.4 * height();
    const double gap = 0.45 * size;
    // The middle from halves: low + high can overflow.
    const double values[3] = {key.high, 0.5 * key.low + 0.5 * key.high, key.low};
    double widest = 0;
    std::string ticks[3];
    for (int i = 0; i < 3; ++i) {
      ticks[i] = number_text(values[i], 3);
      widest = std::max(widest, extent(ticks[i], size).width);
    }
    const Extent label = extent(b.label, size);
    const double label_row = 1.5 * size;
    const double w = std::max(bar_w + gap + widest, label.width);
    const double h = label_row + length + 0.6 * size;
    const auto [x0, y0] = place(b.place, w, h);
    // The label above, left-aligned with the bar.
    text(b.label, x0, y0 + label.ascent, size, label, color_);
    const double top = y0 + label_row;
    OverlayMark bar;
    bar.kind = OverlayMark::kColorBar;
    bar.map = *key.map;
    bar.x = x0;
    bar.y = top;
    bar.w = bar_w;
    bar.h = length;
    bar.box = clipped_box(bar.x, bar.y, bar.x + bar_w, bar.y + length, width(), height());
    marks_.push_back(std::move(bar));
    for (int i = 0; i < 3; ++i) {
      const double y = top + 0.5 * length * i;
      const Extent e = extent(ticks[i], size);
      text(ticks[i], x0 + bar_w + gap, y + 0.5 * e.height() - e.descent, size, e, color_);
    }
  }

  const DrawItems& items_;
  const Scene& scene_;
  int frame_;
  const DrawList& list_;
  double k_, s_, margin_;
  LinearRgb color_;
  TextMeasure measure_;
  std::vector<OverlayMark> marks_;
  std::optional<LabelPlacer> placer_;
  std::vector<FrameArrow> arrows_;
  std::vector<OverlayLabelBox> label_boxes_;
  std::vector<PixelRect> items_boxes_;  // the anchored items laid out before the legend
};

}  // namespace

std::string overlay_counter_text(const Scene& scene, int frame) {
  if (!scene.overlay.counter) return "";
  std::string out;
  for (const CounterPiece& piece : scene.overlay.counter->pieces) {
    switch (piece.kind) {
      case CounterPiece::kText:
        out += piece.text;
        break;
      case CounterPiece::kFrame:
        out += std::to_string(frame);
        break;
      case CounterPiece::kFrames:
        out += std::to_string(scene.animation.frame_count);
        break;
      case CounterPiece::kTime: {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.2f", frame / scene.animation.fps);
        out += buffer;
        break;
      }
    }
  }
  return out;
}

double overlay_font_size(const Scene& scene) {
  const Overlay& ov = scene.overlay;
  const double k = ov.pixel_scale;
  if (ov.font_size > 0) return ov.font_size * k;
  const double shorter = std::min(scene.image.width, scene.image.height) / k;
  return k * std::max(11.0, shorter / 36.0);
}

LinearRgb overlay_text_color(const Scene& scene) {
  const Overlay& ov = scene.overlay;
  if (ov.color_given) return {ov.r, ov.g, ov.b};
  const LinearRgb& bg = scene.image.background;
  const float luminance = 0.2126f * bg.r + 0.7152f * bg.g + 0.0722f * bg.b;  // BT.709, linear
  const bool transparent = scene.image.background_alpha < 0.5f;
  return luminance > 0.18f && !transparent ? LinearRgb{0.01f, 0.01f, 0.012f}
                                           : LinearRgb{0.88f, 0.88f, 0.92f};
}

OverlayFrame overlay_frame(const DrawList& list, int frame) {
  if (!list.items->scene().has_overlay()) return {};
  return Layout(list, frame).frame();
}

std::vector<OverlayMark> overlay_marks(const DrawList& list, int frame) {
  return overlay_frame(list, frame).marks;
}

namespace {

// A halo's clip: its box less the union of the trail dots' discs under it, so that a halo never
// erases a trail; true when one was set (cairo_save'd). One clip path "box + discs" filled
// even-odd is the box less the discs only where no two discs overlap (where an even number
// overlap it is inside again, and a dense trail's dots overlap their neighbours), so the discs
// are dealt into layers of discs that do not overlap (greedily, each into the first layer it
// fits), and each layer is one even-odd clip: cairo intersects successive clips.
bool clip_halo(cairo_t* cr, const OverlayMark& m) {
  if (m.holes.empty()) return false;
  std::vector<std::vector<const OverlayMark::Circle*>> layers;
  for (const OverlayMark::Circle& c : m.holes) {
    const auto apart = [&](const OverlayMark::Circle* o) {
      const double dx = c.x - o->x, dy = c.y - o->y, r = c.r + o->r;
      return dx * dx + dy * dy > r * r;
    };
    auto layer = std::find_if(layers.begin(), layers.end(), [&](const auto& l) {
      return std::all_of(l.begin(), l.end(), apart);
    });
    if (layer == layers.end()) layer = layers.emplace(layers.end());
    layer->push_back(&c);
  }
  cairo_save(cr);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  for (const auto& layer : layers) {
    cairo_rectangle(cr, m.box.x0, m.box.y0, m.box.x1 - m.box.x0, m.box.y1 - m.box.y0);
    for (const OverlayMark::Circle* c : layer) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, c->x, c->y, c->r, 0, 2 * M_PI);
    }
    cairo_clip(cr);
  }
  return true;
}

}  // namespace

void draw_overlay_mark(cairo_t* cr, const OverlayMark& m) {
  switch (m.kind) {
    case OverlayMark::kText:
      set_overlay_font(cr, m.size, m.font);
      cairo_move_to(cr, m.x, m.y);
      cairo_show_text(cr, m.text.c_str());
      cairo_new_path(cr);
      break;
    case OverlayMark::kTextHalo:
    case OverlayMark::kLatexHalo: {
      const bool clipped = clip_halo(cr, m);
      if (m.kind == OverlayMark::kLatexHalo) {
        append_latex_paths(cr, *m.latex, m.x, m.y, m.size);
      } else {
        set_overlay_font(cr, m.size, m.font);
        cairo_move_to(cr, m.x, m.y);
        cairo_text_path(cr, m.text.c_str());
      }
      cairo_set_line_width(cr, 0.3 * m.size);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke(cr);
      if (clipped) cairo_restore(cr);
      break;
    }
    case OverlayMark::kPolygon:
      for (std::size_t i = 0; i < m.points.size(); ++i)
        (i ? cairo_line_to : cairo_move_to)(cr, m.points[i].x, m.points[i].y);
      cairo_close_path(cr);
      cairo_fill(cr);
      break;
    case OverlayMark::kLatex:
      append_latex_paths(cr, *m.latex, m.x, m.y, m.size);
      cairo_fill(cr);
      break;
    case OverlayMark::kLines:
      cairo_set_line_width(cr, m.size);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      for (const OverlayMark::Segment& s : m.segments) {
        cairo_move_to(cr, s.ax, s.ay);
        cairo_line_to(cr, s.bx, s.by);
      }
      cairo_stroke(cr);
      break;
    case OverlayMark::kRect:
      cairo_rectangle(cr, m.x, m.y, m.w, m.h);
      cairo_fill(cr);
      break;
    case OverlayMark::kColorBar:
      cairo_rectangle(cr, m.x, m.y, m.w, m.h);
      cairo_fill(cr);
      break;
  }
}

}  // namespace ndr
