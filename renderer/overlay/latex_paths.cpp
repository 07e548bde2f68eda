#include <cairo.h>
#include <ndrender/overlay/latex_paths.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

namespace ndr {

namespace {

constexpr double kPtPerBp = 72.27 / 72.0;

struct Element {
  std::string name;  // "/g" for a closing tag
  std::map<std::string, std::string> attributes;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// The SVG's elements in order; nullopt when it is not plain XML of elements and attributes.
std::optional<std::vector<Element>> elements(std::string_view s) {
  std::vector<Element> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (is_space(s[i])) {
      ++i;
      continue;
    }
    if (s[i] != '<') return std::nullopt;  // text between elements
    if (s.substr(i, 4) == "<!--" || s.substr(i, 2) == "<?") {
      const std::string_view end = s[i + 1] == '!' ? "-->" : "?>";
      const std::size_t close = s.find(end, i);
      if (close == std::string_view::npos) return std::nullopt;
      i = close + end.size();
      continue;
    }
    Element e;
    std::size_t j = i + 1;
    if (j < s.size() && s[j] == '/') e.name += s[j++];
    while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == ':'))
      e.name += s[j++];
    for (;;) {
      while (j < s.size() && is_space(s[j])) ++j;
      if (j >= s.size()) return std::nullopt;
      if (s[j] == '>' || (s[j] == '/' && j + 1 < s.size() && s[j + 1] == '>')) break;
      std::string key;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == ':' ||
                              s[j] == '-' || s[j] == '_'))
        key += s[j++];
      if (key.empty() || j + 1 >= s.size() || s[j] != '=' || (s[j + 1] != '\'' && s[j + 1] != '"'))
        return std::nullopt;
      const char quote = s[j + 1];
      const std::size_t close = s.find(quote, j + 2);
      if (close == std::string_view::npos) return std::nullopt;
      e.attributes[key] = std::string(s.substr(j + 2, close - j - 2));
      j = close + 1;
    }
    const bool self_closing = s[j] == '/';
    i = j + (self_closing ? 2 : 1);
    out.push_back(std::move(e));
    if (self_closing) out.push_back({"/" + out.back().name, {}});
    if (out.size() > 2 * kMaxElements) return std::nullopt;
  }
  return out;
}

// SVG path data → verbs and points in bp (absolute).
class PathReader {
 public:
  PathReader(std::string_view d, std::size_t& numbers) : d_(d), numbers_(numbers) {}

  bool read(LatexPaths& out, double dx, double dy) {
    out_ = &out;
    dx_ = dx;
    dy_ = dy;
    char command = 0;
    for (;;) {
      skip();
      if (i_ >= d_.size()) return true;
      if (std::isalpha(static_cast<unsigned char>(d_[i_]))) {
        command = d_[i_++];
      } else if (command == 0) {
        return false;
      }
      if (!step(command)) return false;
      if (command == 'M') command = 'L';  // coordinates after a move are lines
      if (command == 'm') command = 'l';
      if (command == 'Z' || command == 'z') command = 0;  // numbers after a close: refused
    }
  }

 private:
  void skip() {
    while (i_ < d_.size() && (is_space(d_[i_]) || d_[i_] == ',')) ++i_;
  }
  bool number(double& v) {
    skip();
    if (++numbers_ > kMaxPathNumbers || i_ >= d_.size()) return false;
    std::size_t j = i_;
    if (d_[j] == '+' || d_[j] == '-') ++j;
    bool digits = false;
    while (j < d_.size() && std::isdigit(static_cast<unsigned char>(d_[j]))) ++j, digits = true;
    if (j < d_.size() && d_[j] == '.') {
      ++j;
      while (j < d_.size() && std::isdigit(static_cast<unsigned char>(d_[j]))) ++j, digits = true;
    }
    if (!digits) return false;
    if (j < d_.size() && (d_[j] == 'e' || d_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < d_.size() && (d_[k] == '+' || d_[k] == '-')) ++k;
      if (k < d_.size() && std::isdigit(static_cast<unsigned char>(d_[k]))) {
        while (k < d_.size() && std::isdigit(static_cast<unsigned char>(d_[k]))) ++k;
        j = k;
      }
    }
    std::string text(d_.substr(i_, j - i_));
    if (text[0] == '+') text.erase(0, 1);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    i_ = j;
    return ec == std::errc() && end == text.data() + text.size() && std::isfinite(v) &&
           std::fabs(v) < 1e6;
  }
  bool point(bool relative, double& x, double& y) {
    if (!number(x) || !number(y)) return false;
    if (relative) x += cx_, y += cy_;
    return true;
  }
  void emit(LatexPaths::Verb verb, std::initializer_list<double> xy) {
    out_->verbs.push_back(verb);
    for (std::size_t k = 0; k < xy.size(); k += 2) {
      out_->points.push_back(xy.begin()[k] + dx_);
      out_->points.push_back(xy.begin()[k + 1] + dy_);
    }
  }
  bool step(char c) {
    const bool rel = std::islower(static_cast<unsigned char>(c));
    double x = 0, y = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
    switch (std::toupper(static_cast<unsigned char>(c))) {
      case 'M':
        if (!point(rel, x, y)) return false;
        emit(LatexPaths::kMove, {x, y});
        sx_ = x, sy_ = y;
        break;
      case 'L':
        if (!point(rel, x, y)) return false;
        emit(LatexPaths::kLine, {x, y});
        break;
      case 'H':
        if (!number(x)) return false;
        x += rel ? cx_ : 0, y = cy_;
        emit(LatexPaths::kLine, {x, y});
        break;
      case 'V':
        if (!number(y)) return false;
        y += rel ? cy_ : 0, x = cx_;
        emit(LatexPaths::kLine, {x, y});
        break;
      case 'C':
      case 'S':
        if (std::toupper(c) == 'C' && !point(rel, x1, y1)) return false;
        if (std::toupper(c) == 'S')
          x1 = last_cubic_ ? 2 * cx_ - kx_ : cx_, y1 = last_cubic_ ? 2 * cy_ - ky_ : cy_;
        if (!point(rel, x2, y2) || !point(rel, x, y)) return false;
        emit(LatexPaths::kCurve, {x1, y1, x2, y2, x, y});
        kx_ = x2, ky_ = y2;
        cx_ = x, cy_ = y, last_cubic_ = true, last_quad_ = false;
        return true;
      case 'Q':
      case 'T':
        if (std::toupper(c) == 'Q' && !point(rel, x1, y1)) return false;
        if (std::toupper(c) == 'T')
          x1 = last_quad_ ? 2 * cx_ - kx_ : cx_, y1 = last_quad_ ? 2 * cy_ - ky_ : cy_;
        if (!point(rel, x, y)) return false;
        emit(LatexPaths::kCurve, {cx_ + 2.0 / 3 * (x1 - cx_), cy_ + 2.0 / 3 * (y1 - cy_),
                                  x + 2.0 / 3 * (x1 - x), y + 2.0 / 3 * (y1 - y), x, y});
        kx_ = x1, ky_ = y1;
        cx_ = x, cy_ = y, last_quad_ = true, last_cubic_ = false;
        return true;
      case 'Z':
        emit(LatexPaths::kClose, {});
        x = sx_, y = sy_;
        break;
      default:
        return false;  // arcs and anything else
    }
    cx_ = x, cy_ = y, last_cubic_ = last_quad_ = false;
    return true;
  }

  std::string_view d_;
  std::size_t& numbers_;
  std::size_t i_ = 0;
  LatexPaths* out_ = nullptr;
  double dx_ = 0, dy_ = 0, cx_ = 0, cy_ = 0, sx_ = 0, sy_ = 0, kx_ = 0, ky_ = 0;
  bool last_cubic_ = false, last_quad_ = false;
};

bool read_number(const Element& e, const char* key, double& v) {
  const auto it = e.attributes.find(key);
  if (it == e.attributes.end()) return false;
  std::size_t numbers = 0;
  LatexPaths scratch;
  const std::string path = "M" + it->second + " 0";  // the path reader's number syntax
  PathReader reader(path, numbers);                  // (which keeps a view of `path`)
  if (!reader.read(scratch, 0, 0) || scratch.points.size() != 2) return false;
  v = scratch.points[0];
  return true;
}

// pt relative to the baseline's left end, and the ink bounds.
void to_points(LatexPaths& p) {
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  for (std::size_t k = 0; k + 1 < p.points.size(); k += 2) {
    double& x = p.points[k];
    double& y = p.points[k + 1];
    x *= kPtPerBp;
    y = y * kPtPerBp - p.height;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (p.points.empty()) x0 = y0 = x1 = y1 = 0;
  p.ink_x0 = x0, p.ink_y0 = y0, p.ink_x1 = x1, p.ink_y1 = y1;
}

}  // namespace

std::optional<LatexPaths> parse_latex_svg(std::string_view svg, double width, double height,
                                          double depth) {
  if (svg.size() > kMaxSvgBytes) return std::nullopt;
  const auto list = elements(svg);
  if (!list) return std::nullopt;
  LatexPaths out;
  out.width = width, out.height = height, out.depth = depth;
  std::map<std::string, LatexPaths> defs;
  std::size_t numbers = 0;
  int defs_depth = 0;
  for (const Element& e : *list) {
    const std::string& n = e.name;
    if (n == "svg" || n == "/svg" || n == "/g" || n == "/path" || n == "/use" || n == "/rect")
      continue;
    if (n == "g") {
      if (e.attributes.count("transform")) return std::nullopt;
    } else if (n == "defs" || n == "/defs") {
      defs_depth += n == "defs" ? 1 : -1;
    } else if (n == "path") {
      const auto d = e.attributes.find("d");
      if (d == e.attributes.end()) return std::nullopt;
      LatexPaths& target =
          defs_depth > 0 ? defs[e.attributes.count("id") ? e.attributes.at("id") : std::string()]
                         : out;
      if (!PathReader(d->second, numbers).read(target, 0, 0)) return std::nullopt;
    } else if (n == "use") {
      double x = 0, y = 0;
      const auto href = e.attributes.find("xlink:href");
      if (!read_number(e, "x", x) || !read_number(e, "y", y) || href == e.attributes.end() ||
          href->second.empty() || href->second[0] != '#')
        return std::nullopt;
      const auto def = defs.find(href->second.substr(1));
      if (def == defs.end()) return std::nullopt;
      if ((out.points.size() + def->second.points.size()) / 2 > kMaxPathNumbers)
        return std::nullopt;
      std::size_t k = 0;
      for (const LatexPaths::Verb v : def->second.verbs) {
        out.verbs.push_back(v);
        const int count = v == LatexPaths::kCurve ? 3 : v == LatexPaths::kClose ? 0 : 1;
        for (int c = 0; c < count; ++c, k += 2) {
          out.points.push_back(def->second.points[k] + x);
          out.points.push_back(def->second.points[k + 1] + y);
        }
      }
    } else if (n == "rect") {
      double x = 0, y = 0, w = 0, h = 0;
      if (!read_number(e, "x", x) || !read_number(e, "y", y) || !read_number(e, "width", w) ||
          !read_number(e, "height", h) || w < 0 || h < 0)
        return std::nullopt;
      out.verbs.insert(out.verbs.end(), {LatexPaths::kMove, LatexPaths::kLine, LatexPaths::kLine,
                                         LatexPaths::kLine, LatexPaths::kClose});
      out.points.insert(out.points.end(), {x, y, x + w, y, x + w, y + h, x, y + h});
    } else {
      return std::nullopt;  // <script>, <image>, <text>, <style>, … : not dvisvgm's text
    }
  }
  to_points(out);
  return out;
}

void append_latex_paths(cairo_t* cr, const LatexPaths& p, double x, double y, double size) {
  const double k = size / 10.0;
  std::size_t i = 0;
  const auto px = [&](std::size_t j) { return x + k * p.points[j]; };
  const auto py = [&](std::size_t j) { return y + k * p.points[j + 1]; };
  for (const LatexPaths::Verb v : p.verbs) {
    switch (v) {
      case LatexPaths::kMove:
        cairo_move_to(cr, px(i), py(i));
        i += 2;
        break;
      case LatexPaths::kLine:
        cairo_line_to(cr, px(i), py(i));
        i += 2;
        break;
      case LatexPaths::kCurve:
        cairo_curve_to(cr, px(i), py(i), px(i + 2), py(i + 2), px(i + 4), py(i + 4));
        i += 6;
        break;
      case LatexPaths::kClose:
        cairo_close_path(cr);
        break;
    }
  }
}

}  // namespace ndr
