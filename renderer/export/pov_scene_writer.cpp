#include <ndrender/export/pov_scene_writer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace ndr {

namespace {

void append(std::string& out, const char* fmt, auto... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  out.append(buf, static_cast<std::size_t>(std::max(0, std::min<int>(n, sizeof buf - 1))));
}

// %.9g keeps float-level precision of every coordinate (POV parses doubles).
void vec(std::string& out, const Eigen::Vector3d& v) {
  append(out, "<%.9g, %.9g, %.9g>", v.x(), v.y(), v.z());
}

void pigment(std::string& out, const PovColor& c) {
  if (c.transmit > 0) {
    append(out, "pigment { rgbt <%.6g, %.6g, %.6g, %.6g> }", c.r, c.g, c.b, c.transmit);
  } else {
    append(out, "pigment { rgb <%.6g, %.6g, %.6g> }", c.r, c.g, c.b);
  }
}

// Whether POV-Ray would drop the triangle (zero area, after the %.9g printing) with a warning.
bool degenerate_triangle(const PovMesh& m, const std::array<std::uint32_t, 3>& t) {
  const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
  const double scale =
      1.0 + std::max({a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(), c.cwiseAbs().maxCoeff()});
  return (b - a).cross(c - a).norm() <= 1e-12 * scale * scale;
}

void write_mesh(std::string& out, const PovMesh& m) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    if (!degenerate_triangle(m, m.triangles[i])) kept.push_back(i);
  }
  if (kept.empty()) return;
  // One texture per distinct colour (a face colour without depth cue: one texture in all).
  std::map<std::array<float, 4>, std::size_t> texture_of;
  std::vector<PovColor> textures;
  std::vector<std::size_t> texture(m.triangles.size());
  for (std::size_t i : kept) {
    const PovColor& c = m.colors[i];
    const auto [it, added] =
        texture_of.emplace(std::array<float, 4>{c.r, c.g, c.b, c.transmit}, textures.size());
    if (added) textures.push_back(c);
    texture[i] = it->second;
  }
  append(out, "mesh2 {\n  vertex_vectors { %zu", m.vertices.size());
  for (const auto& v : m.vertices) {
    out += ", ";
    vec(out, v);
  }
  append(out, " }\n  texture_list { %zu", textures.size());
  for (const PovColor& c : textures) {
    out += ",\n    texture { ";
    pigment(out, c);
    out += " finish { StrokeFinish } }";
  }
  append(out, " }\n  face_indices { %zu", kept.size());
  for (std::size_t i : kept) {
    const auto& t = m.triangles[i];
    append(out, ", <%u, %u, %u>, %zu", t[0], t[1], t[2], texture[i]);
  }
  out += " }\n}\n";
}

}  // namespace

std::string pov_comment_text(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    const bool printable_ascii = c >= 0x20 && c <= 0x7E;
    if (!printable_ascii || c == '"' || c == '\\' || c == '#') c = '?';
  }
  return out;
}

bool is_degenerate(const PovStroke& s) {
  // POV-Ray compares the ends exactly (zero length) and needs positive radii; 1e-9 relative
  // leaves room for the %.9g printing, which could make nearly equal ends print equal.
  const double scale = 1.0 + std::max(s.a.cwiseAbs().maxCoeff(), s.b.cwiseAbs().maxCoeff());
  return (s.b - s.a).norm() <= 1e-9 * scale || !(s.ra > 0) || !(s.rb > 0);
}

std::string pov_source(const PovFrame& f) {
  std::string out;
  out.reserve(256 + 160 * (f.strokes.size() + f.dots.size()));
  out += "// " + pov_comment_text(f.title) + "\n";
  append(out,
         "// Written by ndrender. Render: povray +I<this file> +O<frame>.png +W%d +H%d -D -V +A0.3 "
         "+FN\n",
         f.width, f.height);
  out +=
      "// The camera is ndrender's last projection step 3 -> 2 and framing "
      "(ndrender/export/pov_camera.h).\n";
  out += "#version 3.7;\n";
  out += f.meshes.empty() ? "global_settings { assumed_gamma 1.0 }\n"
                          : "global_settings { assumed_gamma 1.0 max_trace_level 256 }\n";
  append(out, "background { rgb <%.6g, %.6g, %.6g> }\n", f.background.r, f.background.g,
         f.background.b);
  out += "camera {\n";
  out += f.camera.orthographic ? "  orthographic\n" : "  perspective\n";
  out += "  location ";
  vec(out, f.camera.location);
  out += "\n  direction ";
  vec(out, f.camera.direction);
  out += "\n  right ";
  vec(out, f.camera.right);
  out += "\n  up ";
  vec(out, f.camera.up);
  out += "\n}\n";
  if (f.look == PovLook::kFlat) {
    // Unlit: the colour is the pigment, no ambient, no lights (the rasteriser's look).
    out += "#declare StrokeFinish = finish { ambient 0 emission 1 diffuse 0 specular 0 }\n";
  } else {
    out +=
        "#declare StrokeFinish = finish { ambient 0.12 diffuse 0.75 specular 0.35 roughness 0.02 "
        "}\n";
    // Lights above-left and behind the eye, a dimmer fill from the right.
    const Eigen::Vector3d eye = f.camera.location;
    const double reach = 4.0 * (1.0 + f.camera.right.norm() + std::abs(eye.z()));
    append(out, "light_source { <%.6g, %.6g, %.6g> rgb 1.0 }\n", eye.x() - reach, eye.y() + reach,
           eye.z() - reach);
    append(out, "light_source { <%.6g, %.6g, %.6g> rgb 0.35 shadowless }\n", eye.x() + reach,
           eye.y(), eye.z() - reach);
  }
  for (const PovStroke& s : f.strokes) {
    if (is_degenerate(s)) continue;
    // Equal radii within float precision: a cylinder, the simpler and faster primitive.
    if (std::abs(s.ra - s.rb) <= 1e-7 * std::max(s.ra, s.rb)) {
      out += "cylinder { ";
      vec(out, s.a);
      out += ", ";
      vec(out, s.b);
      append(out, ", %.9g ", s.ra);
    } else {
      out += "cone { ";
      vec(out, s.a);
      append(out, ", %.9g, ", s.ra);
      vec(out, s.b);
      append(out, ", %.9g ", s.rb);
    }
    out += "texture { ";
    pigment(out, s.color);
    out += " finish { StrokeFinish } } }\n";
  }
  for (const PovMesh& m : f.meshes) write_mesh(out, m);
  for (const PovDot& d : f.dots) {
    if (!(d.radius > 0)) continue;
    out += "sphere { ";
    vec(out, d.centre);
    append(out, ", %.9g texture { ", d.radius);
    pigment(out, d.color);
    out += " finish { StrokeFinish } } }\n";
  }
  return out;
}

}  // namespace ndr
