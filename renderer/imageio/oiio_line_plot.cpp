#include <OpenImageIO/imagebufalgo.h>
#include <ndrender/core/error.h>
#include <ndrender/imageio/oiio_line_plot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace ndr {

namespace {

using Color = std::array<float, 3>;

constexpr const char* kFont = "DejaVuSans";
constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const Color kInk = {0.15f, 0.15f, 0.15f};
const Color kGrid = {0.88f, 0.88f, 0.88f};
const Color kWhite = {1.0f, 1.0f, 1.0f};

// The raster the plot is drawn on: RGB float, with "over" blending by coverage.
class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), px_(static_cast<size_t>(w) * h * 3, 1.0f) {}

  void blend(int x, int y, const Color& c, double alpha) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_ || alpha <= 0) return;
    const float a = static_cast<float>(std::min(alpha, 1.0));
    float* p = &px_[(static_cast<size_t>(y) * w_ + x) * 3];
    for (int k = 0; k < 3; ++k) p[k] = p[k] * (1 - a) + c[k] * a;
  }

  void fill_rect(double x0, double y0, double x1, double y1, const Color& c) {
    for (int y = static_cast<int>(std::floor(y0)); y < static_cast<int>(std::ceil(y1)); ++y) {
      for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x1)); ++x) {
        // Coverage of the pixel square [x, x+1]×[y, y+1] by the rectangle.
        const double cx = std::max(0.0, std::min(x + 1.0, x1) - std::max<double>(x, x0));
        const double cy = std::max(0.0, std::min(y + 1.0, y1) - std::max<double>(y, y0));
        blend(x, y, c, cx * cy);
      }
    }
  }

  // A segment of the given width with round caps; coverage from the distance of each pixel centre
  // to the segment (a one-pixel linear ramp at the edge).
  void segment(double ax, double ay, double bx, double by, double width, const Color& c,
               double dash = 0) {
    const double r = width / 2;
    const int x0 = static_cast<int>(std::floor(std::min(ax, bx) - r - 1));
    const int x1 = static_cast<int>(std::ceil(std::max(ax, bx) + r + 1));
    const int y0 = static_cast<int>(std::floor(std::min(ay, by) - r - 1));
    const int y1 = static_cast<int>(std::ceil(std::max(ay, by) + r + 1));
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5 - ax, py = y + 0.5 - ay;
        const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
        if (dash > 0 && std::fmod(t * std::sqrt(len2), 2 * dash) > dash) continue;
        const double d = std::hypot(px - t * dx, py - t * dy);
        blend(x, y, c, r + 0.5 - d);
      }
    }
  }

  // A filled shape given by an inside test around (cx, cy), 4×4 supersampled.
  void shape(double cx, double cy, double radius, const std::function<bool(double, double)>& inside,
             const Color& c) {
    for (int y = static_cast<int>(cy - radius - 2); y <= static_cast<int>(cy + radius + 2); ++y) {
      for (int x = static_cast<int>(cx - radius - 2); x <= static_cast<int>(cx + radius + 2); ++x) {
        int hits = 0;
        for (int sy = 0; sy < 4; ++sy) {
          for (int sx = 0; sx < 4; ++sx) {
            hits += inside(x + (sx + 0.5) / 4 - cx, y + (sy + 0.5) / 4 - cy) ? 1 : 0;
          }
        }
        blend(x, y, c, hits / 16.0);
      }
    }
  }

  OIIO::ImageBuf image() const {
    OIIO::ImageBuf buf(OIIO::ImageSpec(w_, h_, 3, OIIO::TypeDesc::FLOAT));
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, px_.data());
    return buf;
  }

 private:
  int w_, h_;
  std::vector<float> px_;
};

// Marker k (circle, square, diamond, triangle up, triangle down, hexagon-ish star) of radius r.
std::function<bool(double, double)> marker(size_t k, double r) {
  switch (k % 6) {
    case 0:
      return [r](double x, double y) { return x * x + y * y <= r * r; };
    case 1:
      return [r](double x, double y) { return std::max(std::abs(x), std::abs(y)) <= 0.85 * r; };
    case 2:
      return [r](double x, double y) { return std::abs(x) + std::abs(y) <= 1.2 * r; };
    case 3:
      return [r](double x, double y) { return y <= 0.8 * r && y >= -r + 2 * std::abs(x) * 0.95; };
    case 4:
      return [r](double x, double y) { return y >= -0.8 * r && y <= r - 2 * std::abs(x) * 0.95; };
    default:
      return [r](double x, double y) {
        return std::min(std::abs(x), std::abs(y)) <= 0.35 * r &&
               std::max(std::abs(x), std::abs(y)) <= r;
      };
  }
}

std::string tick_label(double v, double step) {
  // As many decimals as the step needs to be exact (0.05 → 2, 2.5 → 1, 5 → 0).
  int decimals = 0;
  while (decimals < 12) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
    ++decimals;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-9 ? 0.0 : v);
  return buf;
}

// Text drawing with the font resolved once: "DejaVuSans" by name, else its Debian path.
class TextPen {
 public:
  TextPen() {
    for (const char* f : {kFont, kFontFile}) {
      if (OIIO::ImageBufAlgo::text_size("0", 12, f).defined()) {
        font_ = f;
        return;
      }
    }
    throw OutputError(
        "plot", "cannot load the font DejaVuSans for the plot's text (install fonts-dejavu-core)");
  }

  void draw(OIIO::ImageBuf& image, int x, int y, const std::string& text, int size, const Color& c,
            OIIO::ImageBufAlgo::TextAlignX ax, OIIO::ImageBufAlgo::TextAlignY ay) const {
    if (!OIIO::ImageBufAlgo::render_text(image, x, y, text, size, font_,
                                         OIIO::cspan<float>(c.data(), 3), ax, ay)) {
      throw OutputError("plot", "cannot render text '" + text + "': " + image.geterror());
    }
  }

  int width(const std::string& text, int size) const {
    return OIIO::ImageBufAlgo::text_size(text, size, font_).width();
  }

 private:
  std::string font_;
};

}  // namespace

namespace {

OIIO::ImageBuf render_line_plot_buf(const LinePlot& plot) {
  namespace IBA = OIIO::ImageBufAlgo;
  const TextPen pen;
  const int w = plot.width, h = plot.height;

  // Legend width from the longest label, so long method names never overlap the plot.
  int legend_text = 0;
  for (const PlotSeries& s : plot.series)
    legend_text = std::max(legend_text, pen.width(s.label, 15));
  const int legend_w = legend_text + 62;
  const double left = 92, right = w - legend_w - 40, top = 56, bottom = h - 68;

  // Data range: x as given; y padded by 6% and widened to nice ticks; distances start at 0
  // when the data are close to it.
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const PlotSeries& s : plot.series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      xlo = std::min(xlo, s.x[i]);
      xhi = std::max(xhi, s.x[i]);
      if (std::isfinite(s.y[i])) {
        ylo = std::min(ylo, s.y[i]);
        yhi = std::max(yhi, s.y[i]);
      }
    }
  }
  if (!(xhi > xlo)) xhi = xlo + 1;
  if (!(yhi > ylo)) yhi = ylo + 1;
  const double pad = 0.06 * (yhi - ylo);
  if (ylo >= 0 && ylo - pad < 0.25 * (yhi - ylo))
    ylo = 0;
  else
    ylo -= pad;
  yhi += pad;
  const std::vector<double> yt = nice_ticks(ylo, yhi, 6);
  const std::vector<double> xt = nice_ticks(xlo, xhi, 10);
  ylo = yt.front();
  yhi = yt.back();
  xlo = std::min(xlo, xt.front());
  xhi = std::max(xhi, xt.back());
  auto sx = [&](double x) { return left + (x - xlo) / (xhi - xlo) * (right - left); };
  auto sy = [&](double y) { return bottom - (y - ylo) / (yhi - ylo) * (bottom - top); };

  Canvas canvas(w, h);
  for (double t : yt) canvas.fill_rect(left, sy(t) - 0.5, right, sy(t) + 0.5, kGrid);
  for (double t : xt) canvas.fill_rect(sx(t) - 0.5, top, sx(t) + 0.5, bottom, kGrid);
  for (double xm : plot.x_markers) {
    canvas.segment(sx(xm), top, sx(xm), bottom, 1.4, {0.45f, 0.45f, 0.45f}, 5);
  }
  // Series: lines first, then markers with a white rim on top.
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    for (size_t i = 1; i < s.x.size(); ++i) {
      if (std::isfinite(s.y[i - 1]) && std::isfinite(s.y[i])) {
        canvas.segment(sx(s.x[i - 1]), sy(s.y[i - 1]), sx(s.x[i]), sy(s.y[i]), 2.2, plot_color(k));
      }
    }
  }
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      canvas.shape(sx(s.x[i]), sy(s.y[i]), 5.2, marker(k, 5.2), kWhite);
      canvas.shape(sx(s.x[i]), sy(s.y[i]), 3.8, marker(k, 3.8), plot_color(k));
    }
  }
  // Each series' minimum: a ring around its marker.
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    size_t best = s.y.size();
    for (size_t i = 0; i < s.y.size(); ++i) {
      if (std::isfinite(s.y[i]) && (best == s.y.size() || s.y[i] < s.y[best])) best = i;
    }
    if (best == s.y.size()) continue;
    canvas.shape(
        sx(s.x[best]), sy(s.y[best]), 10,
        [](double x, double y) { return x * x + y * y <= 81 && x * x + y * y >= 56; },
        plot_color(k));
  }
  // Axes box and ticks.
  canvas.fill_rect(left - 0.75, top, left + 0.75, bottom, kInk);
  canvas.fill_rect(right - 0.75, top, right + 0.75, bottom, kInk);
  canvas.fill_rect(left, top - 0.75, right, top + 0.75, kInk);
  canvas.fill_rect(left - 0.75, bottom - 0.75, right + 0.75, bottom + 0.75, kInk);
  for (double t : yt) canvas.fill_rect(left - 6, sy(t) - 0.6, left, sy(t) + 0.6, kInk);
  for (double t : xt) canvas.fill_rect(sx(t) - 0.6, bottom, sx(t) + 0.6, bottom + 6, kInk);
  // Legend box.
  const double lx = right + 24, ly = top;
  const double lh = 14 + 26.0 * plot.series.size();
  canvas.fill_rect(lx - 0.5, ly - 0.5, lx + legend_w + 0.5, ly + lh + 0.5, {0.75f, 0.75f, 0.75f});
  canvas.fill_rect(lx + 0.5, ly + 0.5, lx + legend_w - 0.5, ly + lh - 0.5, kWhite);
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const double y = ly + 20 + 26.0 * k;
    canvas.segment(lx + 10, y, lx + 40, y, 2.2, plot_color(k));
    canvas.shape(lx + 25, y, 5.2, marker(k, 5.2), kWhite);
    canvas.shape(lx + 25, y, 3.8, marker(k, 3.8), plot_color(k));
  }

  OIIO::ImageBuf image = canvas.image();
  using AX = IBA::TextAlignX;
  using AY = IBA::TextAlignY;
  pen.draw(image, static_cast<int>((left + right) / 2), 16, plot.title, 19, kInk, AX::Center,
           AY::Top);
  for (double t : xt) {
    pen.draw(image, static_cast<int>(sx(t)), static_cast<int>(bottom + 10),
             tick_label(t, xt[1] - xt[0]), 14, kInk, AX::Center, AY::Top);
  }
  for (double t : yt) {
    pen.draw(image, static_cast<int>(left - 10), static_cast<int>(sy(t)),
             tick_label(t, yt[1] - yt[0]), 14, kInk, AX::Right, AY::Center);
  }
  pen.draw(image, static_cast<int>((left + right) / 2), static_cast<int>(bottom + 36), plot.x_label,
           16, kInk, AX::Center, AY::Top);
  for (size_t k = 0; k < plot.series.size(); ++k) {
    pen.draw(image, static_cast<int>(lx + 50), static_cast<int>(ly + 20 + 26.0 * k),
             plot.series[k].label, 15, kInk, AX::Left, AY::Center);
  }
  // The y label reads bottom to top: drawn into its own strip, turned a quarter left, pasted.
  if (!plot.y_label.empty()) {
    const int tw = pen.width(plot.y_label, 16) + 8;
    OIIO::ImageBuf strip(OIIO::ImageSpec(tw, 26, 3, OIIO::TypeDesc::FLOAT));
    IBA::fill(strip, OIIO::cspan<float>(kWhite.data(), 3));
    pen.draw(strip, tw / 2, 13, plot.y_label, 16, kInk, AX::Center, AY::Center);
    const OIIO::ImageBuf turned = IBA::rotate270(strip);
    IBA::paste(image, 14, static_cast<int>((top + bottom) / 2 - tw / 2.0), 0, 0, turned);
  }
  return image;
}

}  // namespace

FloatImage oiio_render_line_plot(const LinePlot& plot) {
  const OIIO::ImageBuf image = render_line_plot_buf(plot);
  FloatImage out;
  out.width = image.spec().width;
  out.height = image.spec().height;
  out.channels = 3;
  out.channel_names = {"R", "G", "B"};
  out.encoded = false;
  out.bits = 32;
  out.pixels.resize(std::size_t(out.width) * std::size_t(out.height) * 3);
  image.get_pixels(OIIO::ROI(0, out.width, 0, out.height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT,
                   out.pixels.data());
  return out;
}

}  // namespace ndr
