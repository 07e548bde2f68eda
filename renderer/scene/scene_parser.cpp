#include "scene/scene_parser.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/input_file.h"
#include "scene/json_source_map.h"
#include "scene/nearest_name.h"
#include "scene/scene_keys.h"

namespace ndr {
namespace {

using nlohmann::json;

std::string type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::string:
      return "the string \"" + v.get<std::string>() + "\"";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "the number " + v.dump();
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array of " + std::to_string(v.size());
    default:
      return "an unsupported value";
  }
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s;
}

// Reads one JSON document, recording locations from the source map.
class Reader {
 public:
  Reader(std::string file, const JsonSourceMap& map) : file_(std::move(file)), map_(map) {}

  SourceLocation at(const std::string& pointer) const {
    const TextPosition p = map_.find(pointer).value;
    return {file_, p.line, p.column, pointer};
  }
  SourceLocation key_at(const std::string& pointer) const {
    const TextPosition p = map_.find(pointer).key;
    return {file_, p.line, p.column, pointer};
  }
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw InputError(at(pointer), message);
  }

  static std::string name(const std::string& pointer) { return JsonSourceMap::value_name(pointer); }

  [[noreturn]] void wrong_type(const json& v, const std::string& pointer,
                               const std::string& expected) const {
    fail(pointer, name(pointer) + " is " + type_name(v) + "; expected " + expected);
  }

  void object(const json& v, const std::string& pointer, const std::string& section,
              const std::vector<std::string>& known) const {
    if (!v.is_object())
      wrong_type(v, pointer, "an object with the " + section + " keys (" + join(known) + ")");
    for (const auto& [key, value] : v.items()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const std::string child = pointer + "/" + JsonSourceMap::escape(key);
      const auto suggestion = nearest_name(key, known);
      std::string where = section == "scene" ? "at the top level" : "in the " + section;
      throw InputError(key_at(child),
                       "unknown key \"" + key + "\" " + where +
                           (suggestion ? " (did you mean \"" + *suggestion + "\"?)" : "") +
                           "; expected one of " + join(known));
    }
  }
  void object(const json& v, const std::string& pointer, const std::string& section) const {
    object(v, pointer, section, scene_keys().at(section));
  }

  static const json* member(const json& v, const char* key) {
    const auto it = v.find(key);
    return it == v.end() ? nullptr : &*it;
  }
  static std::string child(const std::string& pointer, const std::string& key) {
    return pointer + "/" + key;
  }

  Located<double> number(const json& v, const std::string& pointer,
                         const std::string& expected = "a number") const {
    if (!v.is_number()) wrong_type(v, pointer, expected);
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(pointer, name(pointer) + " is not finite; expected " + expected);
    return {x, at(pointer)};
  }
  Located<long long> integer(const json& v, const std::string& pointer,
                             const std::string& expected = "an integer") const {
    if (v.is_number_integer() && !v.is_number_unsigned()) return {v.get<long long>(), at(pointer)};
    if (v.is_number_unsigned()) {
      if (v.get<unsigned long long>() >
          static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
        fail(pointer, name(pointer) + " is too large; expected " + expected);
      return {v.get<long long>(), at(pointer)};
    }
    if (v.is_number_float()) {
      const double x = v.get<double>();
      // 60.0 is a whole number written as a float: accept it, as JSON does not distinguish them.
      if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 9e15)
        return {static_cast<long long>(x), at(pointer)};
      if (std::abs(x) >= 9e15)
        fail(pointer, name(pointer) + " is " + v.dump() + ", too large; expected " + expected);
      fail(pointer,
           name(pointer) + " is " + v.dump() + ", not a whole number; expected " + expected);
    }
    wrong_type(v, pointer, expected);
  }
  Located<std::string> string(const json& v, const std::string& pointer,
                              const std::string& expected = "a string") const {
    if (!v.is_string()) wrong_type(v, pointer, expected);
    return {v.get<std::string>(), at(pointer)};
  }

  NumberList numbers(const json& v, const std::string& pointer, const std::string& expected) const {
    if (!v.is_array()) wrong_type(v, pointer, expected);
    NumberList list{at(pointer), {}};
    for (std::size_t i = 0; i < v.size(); ++i)
      list.values.push_back(
          number(v[i], pointer + "/" + std::to_string(i), "a number (in " + expected + ")"));
    return list;
  }
  MatrixDescription matrix(const json& v, const std::string& pointer,
                           const std::string& expected) const {
    if (!v.is_array() || v.empty() || !v[0].is_array()) wrong_type(v, pointer, expected);
    MatrixDescription m{at(pointer), {}};
    for (std::size_t i = 0; i < v.size(); ++i)
      m.rows.push_back(numbers(v[i], pointer + "/" + std::to_string(i),
                               "a row of numbers (in " + expected + ")"));
    return m;
  }

  Located<SrgbColor> color(const json& v, const std::string& pointer) const {
    static const std::string expected =
        "a colour \"#rrggbb\" or [r, g, b] with sRGB components 0 … 1";
    if (v.is_string()) {
      const std::string s = v.get<std::string>();
      const auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
      };
      bool ok = s.size() == 7 && s[0] == '#';
      for (std::size_t i = 1; ok && i < 7; ++i) ok = hex(s[i]) >= 0;
      if (!ok)
        fail(pointer, name(pointer) + " is \"" + s + "\", not a colour; expected " + expected);
      const auto byte = [&](int k) { return (hex(s[1 + 2 * k]) * 16 + hex(s[2 + 2 * k])) / 255.0; };
      return {{byte(0), byte(1), byte(2)}, at(pointer)};
    }
    if (v.is_array()) {
      if (v.size() != 3)
        fail(pointer, name(pointer) + " has " + std::to_string(v.size()) +
                          " components; expected " + expected);
      SrgbColor c;
      double* parts[3] = {&c.r, &c.g, &c.b};
      for (int k = 0; k < 3; ++k)
        *parts[k] = number(v[k], pointer + "/" + std::to_string(k), expected).value;
      return {c, at(pointer)};
    }
    wrong_type(v, pointer, expected);
  }

 private:
  std::string file_;
  const JsonSourceMap& map_;
};

class SceneParser {
 public:
  SceneParser(const Reader& reader) : r_(reader) {}

  SceneDescription scene(const json& root) {
    SceneDescription d;
    r_.object(root, "", "scene");
    d.where = r_.at("");
    if (const json* v = Reader::member(root, "$schema"))
      r_.string(*v, "/$schema", "the schema's path or URL, a string");
    if (const json* v = Reader::member(root, "name"))
      d.name = r_.string(*v, "/name", "the scene's name, a string");
    const json* dim = Reader::member(root, "dim");
    if (!dim)
      r_.fail("",
              "the scene has no \"dim\"; expected \"dim\": n, the number of dimensions (2 … 64)");
    d.dim = r_.integer(*dim, "/dim", "the number of dimensions, an integer 2 … 64");
    if (const json* v = Reader::member(root, "animation"))
      d.animation = animation(*v, "/animation");
    if (const json* v = Reader::member(root, "image")) d.image = image(*v, "/image");
    if (const json* v = Reader::member(root, "camera")) d.camera = camera(*v, "/camera");
    const json* objects = Reader::member(root, "objects");
    if (!objects)
      r_.fail("", "the scene has no \"objects\"; expected \"objects\": [ { \"shape\": … }, … ]");
    if (!objects->is_array() || objects->empty())
      r_.wrong_type(*objects, "/objects", "a non-empty array of objects");
    d.objects_where = r_.at("/objects");
    for (std::size_t i = 0; i < objects->size(); ++i)
      d.objects.push_back(object((*objects)[i], "/objects/" + std::to_string(i)));
    return d;
  }

 private:
  AnimationDescription animation(const json& v, const std::string& p) {
    r_.object(v, p, "animation");
    AnimationDescription a{r_.at(p), {}, {}};
    if (const json* x = Reader::member(v, "frames"))
      a.frames = r_.integer(*x, p + "/frames", "the number of frames, an integer ≥ 1");
    if (const json* x = Reader::member(v, "fps"))
      a.fps = r_.number(*x, p + "/fps", "frames per second, a number > 0");
    return a;
  }

  ImageDescription image(const json& v, const std::string& p) {
    r_.object(v, p, "image");
    ImageDescription im;
    im.where = r_.at(p);
    if (const json* x = Reader::member(v, "width"))
      im.width = r_.integer(*x, p + "/width", "the width in pixels, an integer");
    if (const json* x = Reader::member(v, "height"))
      im.height = r_.integer(*x, p + "/height", "the height in pixels, an integer");
    if (const json* x = Reader::member(v, "antialias"))
      im.antialias =
          r_.integer(*x, p + "/antialias", "the anti-aliasing quality, an integer 0 … 3");
    if (const json* x = Reader::member(v, "background"))
      im.background = r_.color(*x, p + "/background");
    if (const json* x = Reader::member(v, "background_alpha"))
      im.background_alpha =
          r_.number(*x, p + "/background_alpha", "the background's opacity, a number 0 … 1");
    return im;
  }

  void per_step(const json& v, const std::string& p, std::optional<NumberList>& out, bool& single,
                const char* what) {
    const std::string expected =
        std::string("a ") + what + " > 0, or a list of them, one per projection step";
    if (v.is_array()) {
      out = r_.numbers(v, p, expected);
      single = false;
    } else {
      out = NumberList{r_.at(p), {r_.number(v, p, expected)}};
      single = true;
    }
  }

  CameraDescription camera(const json& v, const std::string& p) {
    r_.object(v, p, "camera");
    CameraDescription c;
    c.where = r_.at(p);
    if (const json* x = Reader::member(v, "projection"))
      c.projection = r_.string(*x, p + "/projection", "\"perspective\" or \"orthographic\"");
    if (const json* x = Reader::member(v, "focal_length"))
      per_step(*x, p + "/focal_length", c.focal_length, c.focal_length_single, "focal length");
    if (const json* x = Reader::member(v, "eye_distance"))
      per_step(*x, p + "/eye_distance", c.eye_distance, c.eye_distance_single, "eye distance");
    if (const json* x = Reader::member(v, "scale")) {
      // "fit" (the default) frames the whole animation; a number is an explicit scale.
      if (!(x->is_string() && x->get<std::string>() == "fit"))
        c.scale = r_.number(*x, p + "/scale",
                            "\"fit\" or the pixels per unit of the image plane, a number > 0");
    }
    if (const json* x = Reader::member(v, "margin"))
      c.margin =
          r_.number(*x, p + "/margin", "a fraction of the shorter image side, 0 ≤ margin < 0.5");
    if (const json* x = Reader::member(v, "keys")) c.keys = keys(*x, p + "/keys");
    if (const json* x = Reader::member(v, "interpolation"))
      c.interpolation = interpolation(*x, p + "/interpolation");
    return c;
  }

  Located<std::string> interpolation(const json& v, const std::string& p) {
    return r_.string(v, p, "an interpolation name: " + join(interpolation_names()));
  }

  KeyListDescription keys(const json& v, const std::string& p) {
    if (!v.is_array())
      r_.wrong_type(v, p, "an array of keys [{\"frame\": …, \"rotations\": […]}, …]");
    KeyListDescription list{r_.at(p), {}};
    for (std::size_t i = 0; i < v.size(); ++i)
      list.keys.push_back(key(v[i], p + "/" + std::to_string(i)));
    return list;
  }

  PoseKeyDescription key(const json& v, const std::string& p) {
    r_.object(v, p, "key");
    PoseKeyDescription k;
    k.where = r_.at(p);
    const json* frame = Reader::member(v, "frame");
    if (!frame)
      r_.fail(p, "this key has no \"frame\"; expected \"frame\": the frame number of the key");
    k.frame = r_.number(*frame, p + "/frame", "the key's frame number");
    if (const json* x = Reader::member(v, "matrix"))
      k.matrix = r_.matrix(*x, p + "/matrix", "an n×n rotation matrix [[…], …]");
    if (const json* x = Reader::member(v, "rotations")) {
      const std::string rp = p + "/rotations";
      const std::string expected = "a list of plane rotations [[i, j, degrees], …]";
      if (!x->is_array()) r_.wrong_type(*x, rp, expected);
      k.rotations_where = r_.at(rp);
      k.rotations.emplace();
      for (std::size_t i = 0; i < x->size(); ++i) {
        const std::string ep = rp + "/" + std::to_string(i);
        const json& e = (*x)[i];
        if (!e.is_array() || e.size() != 3)
          r_.wrong_type(e, ep, "a plane rotation [i, j, degrees] (axes numbered from 0)");
        k.rotations->push_back({r_.at(ep),
                                r_.integer(e[0], ep + "/0", "the axis index i, an integer"),
                                r_.integer(e[1], ep + "/1", "the axis index j, an integer"),
                                r_.number(e[2], ep + "/2", "the angle in degrees")});
      }
    }
    if (const json* x = Reader::member(v, "translation"))
      k.translation = r_.numbers(*x, p + "/translation", "a translation [x, y, …] with n numbers");
    return k;
  }

  void covariance(const json& v, const std::string& p, MatrixDescription& cov, bool& diagonal) {
    const std::string expected =
        "a covariance: an n×n symmetric positive-definite matrix, or a list of n variances (its "
        "diagonal)";
    if (v.is_array() && !v.empty() && !v[0].is_array()) {
      NumberList d = r_.numbers(v, p, expected);
      cov = MatrixDescription{d.where, {d}};
      diagonal = true;
    } else {
      cov = r_.matrix(v, p, expected);
      diagonal = false;
    }
  }

  ShapeDescription shape(const json& v, const std::string& p) {
    ShapeDescription s;
    s.where = r_.at(p);
    const std::string types = join(shape_types());
    const auto check_type = [&](const Located<std::string>& t, const std::string& tp) {
      const auto& all = shape_types();
      if (std::find(all.begin(), all.end(), t.value) != all.end()) return;
      const auto suggestion = nearest_name(t.value, all);
      r_.fail(tp, "unknown shape type \"" + t.value + "\"" +
                      (suggestion ? " (did you mean \"" + *suggestion + "\"?)" : "") +
                      "; expected one of " + types);
    };
    if (v.is_string()) {  // "shape": "hypercube"
      s.type = r_.string(v, p);
      check_type(s.type, p);
      const auto& keys = scene_keys().at("shape " + s.type.value);
      if (std::find(keys.begin(), keys.end(), "file") != keys.end() || s.type.value == "mesh" ||
          s.type.value == "gaussian")
        r_.fail(p, "\"shape\": \"" + s.type.value +
                       "\" needs more than its name; expected an object {\"type\": \"" +
                       s.type.value + "\", …} with the keys " + join(keys));
      return s;
    }
    if (!v.is_object())
      r_.wrong_type(v, p, "a shape name (" + types + ") or an object {\"type\": …}");
    const json* type = Reader::member(v, "type");
    if (!type) r_.fail(p, "this shape has no \"type\"; expected \"type\": one of " + types);
    s.type = r_.string(*type, p + "/type", "a shape type: one of " + types);
    check_type(s.type, p + "/type");
    r_.object(v, p, "shape " + s.type.value);
    if (const json* x = Reader::member(v, "scale"))
      s.scale = r_.number(*x, p + "/scale", "a scale factor > 0");
    if (const json* x = Reader::member(v, "file"))
      s.file = r_.string(*x, p + "/file", "a file name, relative to the scene file's folder");
    if (const json* x = Reader::member(v, "vertices"))
      s.vertices = r_.matrix(*x, p + "/vertices", "a list of vertices [[x, y, …], …]");
    if (const json* x = Reader::member(v, "edges")) {
      const std::string ep = p + "/edges";
      if (!x->is_array())
        r_.wrong_type(*x, ep, "a list of edges [[a, b], …] (0-based vertex indices)");
      s.edges_where = r_.at(ep);
      s.edges.emplace();
      for (std::size_t i = 0; i < x->size(); ++i) {
        const std::string ip = ep + "/" + std::to_string(i);
        const json& e = (*x)[i];
        if (!e.is_array() || e.size() != 2)
          r_.wrong_type(e, ip, "an edge [a, b] of two vertex indices");
        s.edges->push_back({r_.at(ip),
                            {r_.integer(e[0], ip + "/0", "a vertex index, an integer ≥ 0"),
                             r_.integer(e[1], ip + "/1", "a vertex index, an integer ≥ 0")}});
      }
    }
    if (const json* x = Reader::member(v, "keys")) {
      const std::string kp = p + "/keys";
      if (!x->is_array())
        r_.wrong_type(*x, kp,
                      "a list of Gaussian keys [{\"frame\": …, \"mean\": […], \"cov\": [[…]]}, …]");
      s.gaussian_keys_where = r_.at(kp);
      s.gaussian_keys.emplace();
      for (std::size_t i = 0; i < x->size(); ++i) {
        const std::string ip = kp + "/" + std::to_string(i);
        const json& e = (*x)[i];
        r_.object(e, ip, "gaussian key");
        GaussianKeyDescription g;
        g.where = r_.at(ip);
        const json* frame = Reader::member(e, "frame");
        const json* mean = Reader::member(e, "mean");
        const json* cov = Reader::member(e, "cov");
        if (!frame || !mean || !cov)
          r_.fail(ip, std::string("this Gaussian key has no \"") +
                          (!frame  ? "frame"
                           : !mean ? "mean"
                                   : "cov") +
                          "\"; expected {\"frame\": …, \"mean\": […], \"cov\": [[…]]}");
        g.frame = r_.number(*frame, ip + "/frame", "the key's frame number");
        g.mean = r_.numbers(*mean, ip + "/mean", "a mean [x, y, …] with n numbers");
        covariance(*cov, ip + "/cov", g.cov, g.cov_is_diagonal);
        s.gaussian_keys->push_back(std::move(g));
      }
    }
    if (const json* x = Reader::member(v, "mean"))
      s.mean = r_.numbers(*x, p + "/mean", "a mean [x, y, …] with n numbers");
    if (const json* x = Reader::member(v, "cov")) {
      s.cov.emplace();
      covariance(*x, p + "/cov", *s.cov, s.cov_is_diagonal);
    }
    if (const json* x = Reader::member(v, "method"))
      s.method = r_.string(*x, p + "/method", "a Gaussian interpolation method name");
    if (const json* x = Reader::member(v, "sigma"))
      s.sigma =
          r_.number(*x, p + "/sigma", "the number of standard deviations drawn, a number > 0");
    if (const json* x = Reader::member(v, "segments"))
      s.segments = r_.integer(*x, p + "/segments", "the segments per ellipse, a multiple of 4");
    return s;
  }

  StyleDescription style(const json& v, const std::string& p) {
    r_.object(v, p, "style");
    StyleDescription s;
    s.where = r_.at(p);
    if (const json* x = Reader::member(v, "edge_color"))
      s.edge_color = r_.color(*x, p + "/edge_color");
    if (const json* x = Reader::member(v, "vertex_color"))
      s.vertex_color = r_.color(*x, p + "/vertex_color");
    if (const json* x = Reader::member(v, "depth_color"))
      s.depth_color = r_.color(*x, p + "/depth_color");
    if (const json* x = Reader::member(v, "opacity"))
      s.opacity = r_.number(*x, p + "/opacity", "an opacity 0 … 1");
    if (const json* x = Reader::member(v, "edge_width"))
      s.edge_width = r_.number(*x, p + "/edge_width", "an edge width in pixels");
    if (const json* x = Reader::member(v, "vertex_radius"))
      s.vertex_radius = r_.number(*x, p + "/vertex_radius", "a vertex radius in pixels");
    if (const json* x = Reader::member(v, "depth_cue"))
      s.depth_cue = r_.string(*x, p + "/depth_cue", "\"none\", \"fade\" or \"hue\"");
    if (const json* x = Reader::member(v, "depth_cue_strength"))
      s.depth_cue_strength = r_.number(*x, p + "/depth_cue_strength", "a strength 0 … 1");
    return s;
  }

  TrailDescription trail(const json& v, const std::string& p) {
    r_.object(v, p, "trail");
    TrailDescription t;
    t.where = r_.at(p);
    const json* vertices = Reader::member(v, "vertices");
    if (!vertices)
      r_.fail(p,
              "this trail has no \"vertices\"; expected \"vertices\": [index, …], the vertices to "
              "follow");
    const std::string vp = p + "/vertices";
    if (!vertices->is_array()) r_.wrong_type(*vertices, vp, "a list of vertex indices [i, …]");
    t.vertices_where = r_.at(vp);
    for (std::size_t i = 0; i < vertices->size(); ++i)
      t.vertices.push_back(r_.integer((*vertices)[i], vp + "/" + std::to_string(i),
                                      "a vertex index, an integer ≥ 0"));
    if (const json* x = Reader::member(v, "color")) t.color = r_.color(*x, p + "/color");
    if (const json* x = Reader::member(v, "dot_radius"))
      t.dot_radius = r_.number(*x, p + "/dot_radius", "a dot radius in pixels");
    if (const json* x = Reader::member(v, "every"))
      t.every = r_.integer(*x, p + "/every", "a dot every this many frames, an integer ≥ 1");
    if (const json* x = Reader::member(v, "length"))
      t.length = r_.integer(*x, p + "/length", "how many frames back, an integer ≥ 0 (0: all)");
    return t;
  }

  ObjectDescription object(const json& v, const std::string& p) {
    r_.object(v, p, "object");
    ObjectDescription o;
    o.where = r_.at(p);
    if (const json* x = Reader::member(v, "name"))
      o.name = r_.string(*x, p + "/name", "the object's name, a string");
    const json* shape_value = Reader::member(v, "shape");
    if (!shape_value)
      r_.fail(p, "this object has no \"shape\"; expected \"shape\": one of " + join(shape_types()) +
                     ", or {\"type\": …}");
    o.shape = shape(*shape_value, p + "/shape");
    if (const json* x = Reader::member(v, "style")) o.style = style(*x, p + "/style");
    if (const json* x = Reader::member(v, "trails")) {
      if (!x->is_array())
        r_.wrong_type(*x, p + "/trails", "a list of trails [{\"vertices\": […]}, …]");
      for (std::size_t i = 0; i < x->size(); ++i)
        o.trails.push_back(trail((*x)[i], p + "/trails/" + std::to_string(i)));
    }
    if (const json* x = Reader::member(v, "keys")) o.keys = keys(*x, p + "/keys");
    if (const json* x = Reader::member(v, "interpolation"))
      o.interpolation = interpolation(*x, p + "/interpolation");
    return o;
  }

  const Reader& r_;
};

// nlohmann's syntax message without its "[json.exception…] parse error at line L, column C: "
// prefix, which we replace with our own position.
std::string syntax_message(const json::parse_error& e) {
  std::string m = e.what();
  const std::string marker = "column ";
  const std::size_t at = m.find(marker);
  if (at != std::string::npos) {
    const std::size_t colon = m.find(": ", at);
    if (colon != std::string::npos) m = m.substr(colon + 2);
  } else if (const std::size_t colon = m.find("] "); colon != std::string::npos) {
    m = m.substr(colon + 2);
  }
  return m;
}

}  // namespace

SceneDescription parse_scene(const std::string& text, const std::string& file,
                             const std::string& directory) {
  json root;
  try {
    root = json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based: the last character read, where the error was seen.
    const std::size_t byte = e.byte == 0 ? 0 : e.byte - 1;
    const TextPosition p = text_position(text, byte);
    std::string message = syntax_message(e);
    // The commonest slip in hand-written JSON: nlohmann 3.11 has no trailing commas.
    std::size_t k = std::min(byte, text.size());
    while (k > 0 && std::isspace(static_cast<unsigned char>(text[k - 1]))) --k;
    if (k > 0 && text[k - 1] == ',' && byte < text.size() &&
        (text[byte] == '}' || text[byte] == ']'))
      message += " (a trailing comma before '" + std::string(1, text[byte]) + "' is not allowed)";
    throw InputError(SourceLocation{file, p.line, p.column, {}}, message);
  }
  const JsonSourceMap map = JsonSourceMap::scan(text);
  const Reader reader(file, map);
  if (!map.duplicate_keys().empty()) {
    const auto& dup = map.duplicate_keys().front();
    throw InputError(SourceLocation{file, dup.again.line, dup.again.column, dup.pointer},
                     Reader::name(dup.pointer) + " is given twice (first at line " +
                         std::to_string(dup.first.line) + ", column " +
                         std::to_string(dup.first.column) + "); expected each key once");
  }
  if (!root.is_object()) reader.wrong_type(root, "", "an object {\"dim\": …, \"objects\": […]}");
  SceneParser parser(reader);
  SceneDescription d = parser.scene(root);
  d.file = file;
  d.directory = directory;
  return d;
}

SceneDescription parse_scene_file(const std::filesystem::path& path) {
  const std::string text = read_input_file(path, "scene file", {}, kMaxSceneFileBytes);
  const std::filesystem::path dir =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  return parse_scene(text, path.string(), dir.string());
}

}  // namespace ndr
