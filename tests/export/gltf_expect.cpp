// gltf_expect SCENE OUT.json [MAX_KEYS] [--max-keys N] [--faces] [--edges lines|tubes|ribbons]:
// what three.js must find in `ndrender export gltf SCENE` (with the same options), worked out from
// the scene itself rather than from the exporter's output:
//  - one node per object, named after it, with primitives "edges" (LINES: the mesh's V vertices,
//    2·E indices for its E edges that join two different vertices), "vertices" (POINTS, V, when
//    the style draws vertex dots) and "trail t" (POINTS, one per trail vertex and dot frame
//    k ≡ 0 mod every);
//  - K = min(frames, MAX_KEYS) keyed frames frame_i = round(i·(F − 1)/(K − 1)), K − 1 morph
//    targets, a clip of (F − 1)/fps seconds;
//  - at the first, a middle and the last key: every vertex at (y_1, y_2, −y_3) of the rasteriser's
//    projection chain stopped at 3-D, with the rasteriser's depth-cued colours; trail dots where
//    the trail showed them, the others on their vertex (positions of the first 2048 vertices of
//    each primitive: three_check.mjs compares that prefix);
//  - --edges tubes|ribbons: "edges" is TRIANGLES, 2·ring vertices per edge (ring = 8 around a tube,
//    2 across a ribbon) and 6·ring (6) indices; at the checked keys each ring's mean is its end of
//    the edge (the ring's offsets cancel) and each ring vertex is ρ = r·w/(s·f) from it, r = half
//    the edge width in pixels (gltf_exporter.h);
//  - --faces: "faces" TRIANGLES over the V vertices with 3·Σ(k_f − 2) indices for faces of k_f
//    corners, at the vertices' positions with the depth-cued face colour, alpha × face_opacity
//    (with per-face colours, e.g. shrunk cells', over one copy per vertex and colour);
//  - the camera: the vertices of the first key, seen by the file's camera, land on the pixels of
//    ndrender's last step and framing (pov_pixel_of), within `camera.tolerance_px`.
#include <ndrender/export/gltf_exporter.h>
#include <ndrender/export/pov_camera.h>
#include <ndrender/export/view_3d.h>
#include <ndrender/scene/scene_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

using nlohmann::json;

namespace {

void push3(json& a, const Eigen::Vector3d& p) {
  a.push_back(p.x());
  a.push_back(p.y());
  a.push_back(-p.z());  // glTF z = −y_3
}

}  // namespace

// The faces' points with per-face colours (the rule of face_drawing.h, restated): one point per
// (vertex, colour) pair, in order of first appearance along the faces.
struct FacePoints {
  std::vector<std::uint32_t> vertex;
  std::vector<ndr::LinearRgb> colour;
};

FacePoints face_points(const ndr::SceneObject& o) {
  FacePoints out;
  for (std::size_t f = 0; f < o.mesh.faces.size(); ++f) {
    const ndr::LinearRgb c = o.face_colors.empty() ? o.style.face_color : o.face_colors[f];
    for (std::uint32_t v : o.mesh.faces[f]) {
      bool seen = false;
      for (std::size_t j = 0; j < out.vertex.size() && !seen; ++j)
        seen = out.vertex[j] == v && out.colour[j].r == c.r && out.colour[j].g == c.g &&
               out.colour[j].b == c.b;
      if (!seen) {
        out.vertex.push_back(v);
        out.colour.push_back(c);
      }
    }
  }
  return out;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: gltf_expect SCENE OUT.json [MAX_KEYS] [--faces] [--edges "
                 "lines|tubes|ribbons]\n");
    return 2;
  }
  try {
    const ndr::Scene scene = ndr::load_scene(argv[1]);
    int max_keys = 128;
    bool faces = false;
    std::string edges = "lines";
    for (int i = 3; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--faces") {
        faces = true;
      } else if (a == "--edges" && i + 1 < argc) {
        edges = argv[++i];
      } else if (a == "--max-keys" && i + 1 < argc) {
        max_keys = std::stoi(argv[++i]);
      } else {
        max_keys = std::stoi(a);
      }
    }
    const int ring = edges == "tubes" ? ndr::kGltfTubeSides : edges == "ribbons" ? 2 : 0;
    const int frames = std::max(1, scene.animation.frame_count);
    const int keys = std::min(frames, max_keys);
    std::vector<int> key_frames;
    for (int i = 0; i < keys; ++i) {
      key_frames.push_back(keys == 1 ? 0 : int(std::lround(double(i) * (frames - 1) / (keys - 1))));
    }
    const double fps = scene.animation.fps;
    const ndr::View3d view(scene);

    json expect;
    expect["targets"] = keys - 1;
    expect["duration"] = keys > 1 ? (frames - 1) / fps : 0.0;
    expect["nodes"] = json::array();
    for (const auto& obj : scene.objects) {
      json prims = json::array();
      std::size_t lines = 0;
      for (const auto& e : obj.mesh.edges) lines += e[0] != e[1];
      const auto nv = obj.mesh.vertices.cols();
      if (lines && ring == 0)
        prims.push_back(
            {{"name", "edges"}, {"mode", "LINES"}, {"vertices", nv}, {"indices", 2 * lines}});
      if (lines && ring > 0 && obj.style.edge_width_px > 0)
        prims.push_back({{"name", "edges"},
                         {"mode", "TRIANGLES"},
                         {"vertices", 2 * ring * lines},
                         {"indices", lines * (ring == 2 ? 6 : 6 * ring)}});
      if (obj.style.vertex_radius_px > 0)
        prims.push_back(
            {{"name", "vertices"}, {"mode", "POINTS"}, {"vertices", nv}, {"indices", 0}});
      for (std::size_t t = 0; t < obj.trails.size(); ++t) {
        const int every = std::max(1, obj.trails[t].every);
        const std::size_t dots =
            std::size_t((frames + every - 1) / every) * obj.trails[t].vertices.size();
        if (dots)
          prims.push_back({{"name", "trail " + std::to_string(t)},
                           {"mode", "POINTS"},
                           {"vertices", dots},
                           {"indices", 0}});
      }
      if (faces && obj.style.face_opacity > 0 && !obj.mesh.faces.empty()) {
        std::size_t triangles = 0;
        for (std::size_t f = 0; f < obj.mesh.faces.size(); ++f)
          triangles += obj.mesh.faces[f].size() - 2;
        prims.push_back({{"name", "faces"},
                         {"mode", "TRIANGLES"},
                         {"vertices", obj.face_colors.empty() ? std::size_t(nv)
                                                              : face_points(obj).vertex.size()},
                         {"indices", 3 * triangles}});
      }
      expect["nodes"].push_back({{"name", obj.name}, {"primitives", prims}});
    }

    expect["frames"] = json::array();
    std::vector<int> check{0, keys / 2, keys - 1};
    check.erase(std::unique(check.begin(), check.end()), check.end());
    std::vector<std::optional<ndr::View3dPoint>> pts;
    for (int ki : check) {
      const int f = key_frames[ki];
      json fr{{"frame", f}, {"time", f / fps}, {"nodes", json::array()}};
      for (int o = 0; o < int(scene.objects.size()); ++o) {
        const auto& obj = scene.objects[o];
        view.vertices(o, f, pts);
        json prims = json::array();
        json pos = json::array(), ce = json::array(), cv = json::array();
        // The first kMaxChecked vertices: enough to catch a wrong key, target or axis, while the
        // expectation of a 20-cube (a million vertices) stays small.
        constexpr std::size_t kMaxChecked = 2048;
        for (std::size_t j = 0; j < std::min(pts.size(), kMaxChecked); ++j) {
          const auto& q = pts[j];
          push3(pos, q->p);
          for (float c : view.cued_colour(obj.style.edge_color, obj.style, q->depth))
            ce.push_back(c);
          for (float c : view.cued_colour(obj.style.vertex_color, obj.style, q->depth))
            cv.push_back(c);
        }
        bool lines = false;
        for (const auto& e : obj.mesh.edges) lines |= e[0] != e[1];
        if (lines && ring == 0) prims.push_back({{"positions", pos}, {"colors", ce}});
        if (lines && ring > 0 && obj.style.edge_width_px > 0) {
          // Ring centres (the edge's ends) and radii, for the first kMaxChecked edges.
          json centres = json::array(), radii = json::array();
          const double r = 0.5 * obj.style.edge_width_px;
          std::size_t listed = 0;
          for (const auto& e : obj.mesh.edges) {
            if (e[0] == e[1]) continue;
            if (++listed > kMaxChecked) break;
            for (std::uint32_t v : e) {
              const auto& q = pts[v];
              push3(centres, q->p);
              radii.push_back(
                  ndr::pixels_to_world(view.last_step(), view.image_framing(), q->p, r));
            }
          }
          prims.push_back({{"rings", {{"size", ring}, {"centres", centres}, {"radii", radii}}}});
        }
        if (obj.style.vertex_radius_px > 0) prims.push_back({{"positions", pos}, {"colors", cv}});
        for (const auto& trail : obj.trails) {
          const int every = std::max(1, trail.every);
          const int first = trail.length > 0 ? std::max(0, f - trail.length) : 0;
          json tp = json::array();
          for (std::uint32_t v : trail.vertices) {
            for (int k = 0; k < frames; k += every) {
              const bool shown = k >= first && k <= f;
              push3(tp, view.vertex(o, v, shown ? k : f)->p);
            }
          }
          if (!trail.vertices.empty()) prims.push_back({{"positions", tp}});
        }
        if (faces && obj.style.face_opacity > 0 && !obj.mesh.faces.empty()) {
          json fp = json::array(), fc = json::array();
          auto add = [&](const std::optional<ndr::View3dPoint>& q, const ndr::LinearRgb& base) {
            push3(fp, q->p);
            Eigen::Vector4f c = view.cued_colour(base, obj.style, q->depth);
            c[3] *= obj.style.face_opacity;
            for (float x : c) fc.push_back(x);
          };
          if (!obj.face_colors.empty()) {
            const FacePoints face_pts = face_points(obj);
            for (std::size_t j = 0; j < std::min(face_pts.vertex.size(), kMaxChecked); ++j)
              add(pts[face_pts.vertex[j]], face_pts.colour[j]);
          } else {
            for (std::size_t j = 0; j < std::min(pts.size(), kMaxChecked); ++j)
              add(pts[j], obj.style.face_color);
          }
          prims.push_back({{"positions", fp}, {"colors", fc}});
        }
        fr["nodes"].push_back({{"name", obj.name}, {"primitives", prims}});
      }
      expect["frames"].push_back(fr);
    }
    {
      // The camera: the first key's vertices of every object and their pixels in ndrender's
      // picture. Tolerance: 1e-3 px where the framing is centred on the eye's axis or the camera
      // orthographic (glTF's frustum is then exact; float32 positions). A fitted, off-centre
      // framing turns the camera instead, which keeps every point on its ray but tilts the image
      // plane by atan(|c|/f): measured 0.005–4.7 px over scenes/ (ctest -V prints the worst per
      // file; 4.7 px is gaussian_spline_3d at 960×540, whose fitted framing is far off the axis),
      // so 0.5 % of the picture's diagonal, at least 2.5 px (5.5 px at 960×540); a camera off the
      // eye, a swapped axis or a yfov 3 % off moves the picture's outer points by about 3 times
      // that.
      json points = json::array(), pixels = json::array();
      for (int o = 0; o < int(scene.objects.size()); ++o) {
        view.vertices(o, key_frames[0], pts);
        for (std::size_t j = 0; j < std::min<std::size_t>(pts.size(), 256); ++j) {
          push3(points, pts[j]->p);
          const Eigen::Vector2d px =
              ndr::pov_pixel_of(view.last_step(), view.image_framing(), pts[j]->p);
          pixels.push_back(px.x());
          pixels.push_back(px.y());
        }
      }
      const bool centred = view.framing().centre.norm() == 0 || !view.last_step().perspective;
      const double off_centre_px =
          std::max(2.5, 0.005 * std::hypot(double(scene.image.width), double(scene.image.height)));
      expect["camera"] = {{"width", scene.image.width},
                          {"height", scene.image.height},
                          {"tolerance_px", centred ? 1e-3 : off_centre_px},
                          {"points", points},
                          {"pixels", pixels}};
    }
    std::ofstream(argv[2]) << expect.dump() << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gltf_expect: %s\n", e.what());
    return 1;
  }
  return 0;
}
