// gltf_expect SCENE OUT.json [MAX_KEYS]: what three.js must find in `ndrender export gltf SCENE`,
// worked out from the scene itself rather than from the exporter's output:
//  - one node per object, named after it, with primitives "edges" (LINES: the mesh's V vertices,
//    2·E indices for its E edges that join two different vertices), "vertices" (POINTS, V, when
//    the style draws vertex dots) and "trail t" (POINTS, one per trail vertex and dot frame
//    k ≡ 0 mod every);
//  - K = min(frames, MAX_KEYS) keyed frames frame_i = round(i·(F − 1)/(K − 1)), K − 1 morph
//    targets, a clip of (F − 1)/fps seconds;
//  - at the first, a middle and the last key: every vertex at (y_1, y_2, −y_3) of the rasteriser's
//    projection chain stopped at 3-D, with the rasteriser's depth-cued colours; trail dots where
//    the trail showed them, the others on their vertex (positions of the first 2048 vertices of
//    each primitive: three_check.mjs compares that prefix).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "export/view_3d.h"
#include "scene/scene_loader.h"

using nlohmann::json;

namespace {

void push3(json& a, const Eigen::Vector3d& p) {
  a.push_back(p.x());
  a.push_back(p.y());
  a.push_back(-p.z());  // glTF z = −y_3
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: gltf_expect SCENE OUT.json [MAX_KEYS]\n");
    return 2;
  }
  try {
    const ndr::Scene scene = ndr::load_scene(argv[1]);
    const int max_keys = argc > 3 ? std::stoi(argv[3]) : 128;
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
      if (lines)
        prims.push_back(
            {{"name", "edges"}, {"mode", "LINES"}, {"vertices", nv}, {"indices", 2 * lines}});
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
        if (lines) prims.push_back({{"positions", pos}, {"colors", ce}});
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
        fr["nodes"].push_back({{"name", obj.name}, {"primitives", prims}});
      }
      expect["frames"].push_back(fr);
    }
    std::ofstream(argv[2]) << expect.dump() << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gltf_expect: %s\n", e.what());
    return 1;
  }
  return 0;
}
