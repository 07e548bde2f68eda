// gltf_fixture OUT_STEM: write a small synthetic LineAnimation through the glTF writer as
// OUT_STEM.glb and OUT_STEM.gltf, plus OUT_STEM.expect.json with what three.js must see.
//
// The data are known in closed form, so they test the encoding on its own (morph deltas, the
// one-hot weights, key times, colours with alpha, LINES + POINTS sharing one POSITION stream,
// a translucent second mesh) before any scene is involved:
//  - mesh "square": 4 vertices on the unit circle at angles φ_i(t) = π/2·i + t (t in keys 0..4,
//    at 0.25 s apart), z = 0.3·t; edges i–(i+1) mod 4 as LINES, the vertices as POINTS; the edge
//    colour fades linearly from white to blue over the keys;
//  - mesh "trail": 3 points at (k, −1, 0) for k = 0, 1, 2 that move up by 0.5 per key, alpha 0.5;
//  - the square's inside as TRIANGLES (0 1 2, 0 2 3) in a colour of alpha 0.4 (BLEND,
//    double-sided), and a perspective camera on the +z axis looking at the origin.
#include <ndrender/export/gltf_writer.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

using ndr::LineAnimation;

namespace {

LineAnimation make_animation() {
  constexpr int kKeys = 5;
  LineAnimation a;
  for (int k = 0; k < kKeys; ++k) {
    a.key_times.push_back(0.25 * k);
    a.key_frames.push_back(k);
  }
  a.extras = {{"n", 3}, {"source", "synthetic"}, {"fps", 4.0}};

  ndr::LineMesh square;
  square.name = "square";
  square.positions.resize(1);
  square.colors.resize(2);
  for (int k = 0; k < kKeys; ++k) {
    Eigen::Matrix3Xf p(3, 4);
    Eigen::Matrix4Xf c(4, 4);
    for (int i = 0; i < 4; ++i) {
      const double phi = M_PI / 2 * i + k;
      p.col(i) << float(std::cos(phi)), float(std::sin(phi)), float(0.3 * k);
      const float s = float(k) / (kKeys - 1);
      c.col(i) << 1 - s, 1 - s, 1, 1;
    }
    square.positions[0].keys.push_back(p);
    square.colors[0].keys.push_back(c);
  }
  square.colors[1].keys.push_back(Eigen::Matrix4Xf::Constant(4, 4, 1.0f));  // static vertex colour
  Eigen::Matrix4Xf fill(4, 4);
  fill.colwise() = Eigen::Vector4f(0.2f, 0.6f, 0.3f, 0.4f);
  square.colors.push_back({{fill}});
  ndr::LinePrimitive edges{"edges", ndr::LineMode::kLines, 0, 0, {0, 1, 1, 2, 2, 3, 3, 0}};
  ndr::LinePrimitive vertices{"vertices", ndr::LineMode::kPoints, 0, 1, {}};
  ndr::LinePrimitive inside{"faces", ndr::LineMode::kTriangles, 0, 2, {0, 1, 2, 0, 2, 3}};
  square.primitives = {edges, vertices, inside};
  square.extras = {{"object", "square"}};

  ndr::LineMesh trail;
  trail.name = "trail";
  trail.positions.resize(1);
  trail.colors.resize(1);
  for (int k = 0; k < kKeys; ++k) {
    Eigen::Matrix3Xf p(3, 3);
    for (int i = 0; i < 3; ++i) p.col(i) << float(i), float(-1 + 0.5 * k), 0.0f;
    trail.positions[0].keys.push_back(p);
  }
  Eigen::Matrix4Xf tc(4, 3);
  tc.setConstant(0.5f);
  trail.colors[0].keys.push_back(tc);
  trail.primitives = {{"trail 0", ndr::LineMode::kPoints, 0, 0, {}}};
  a.meshes = {square, trail};
  ndr::GltfCamera camera;
  camera.position = {0, 0, 5};
  camera.yfov = 0.8;
  camera.aspect = 4.0 / 3.0;
  camera.znear = 0.5;
  camera.zfar = 20;
  a.camera = camera;
  return a;
}

nlohmann::json flat(const Eigen::MatrixXf& m) {
  nlohmann::json out = nlohmann::json::array();
  for (int c = 0; c < m.cols(); ++c)
    for (int r = 0; r < m.rows(); ++r) out.push_back(m(r, c));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gltf_fixture OUT_STEM\n");
    return 2;
  }
  const std::string stem = argv[1];
  const LineAnimation a = make_animation();
  try {
    ndr::write_gltf(a, stem + ".glb");
    ndr::write_gltf(a, stem + ".gltf");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gltf_fixture: %s\n", e.what());
    return 1;
  }
  nlohmann::json expect;
  expect["targets"] = a.key_times.size() - 1;
  expect["duration"] = a.key_times.back();
  expect["nodes"] = {
      {{"name", "square"},
       {"primitives",
        {{{"name", "edges"}, {"mode", "LINES"}, {"vertices", 4}, {"indices", 8}},
         {{"name", "vertices"}, {"mode", "POINTS"}, {"vertices", 4}, {"indices", 0}},
         {{"name", "faces"}, {"mode", "TRIANGLES"}, {"vertices", 4}, {"indices", 6}}}}},
      {{"name", "trail"},
       {"primitives",
        {{{"name", "trail 0"}, {"mode", "POINTS"}, {"vertices", 3}, {"indices", 0}}}}}};
  expect["frames"] = nlohmann::json::array();
  for (std::size_t k = 0; k < a.key_times.size(); ++k) {
    nlohmann::json frame{{"frame", a.key_frames[k]}, {"time", a.key_times[k]}};
    const auto& sq = a.meshes[0];
    const auto& tr = a.meshes[1];
    frame["nodes"] = {
        {{"name", "square"},
         {"primitives",
          {{{"positions", flat(sq.positions[0].keys[k])}, {"colors", flat(sq.colors[0].keys[k])}},
           {{"positions", flat(sq.positions[0].keys[k])}, {"colors", flat(sq.colors[1].keys[0])}},
           {{"positions", flat(sq.positions[0].keys[k])},
            {"colors", flat(sq.colors[2].keys[0])}}}}},
        {{"name", "trail"}, {"primitives", {{{"positions", flat(tr.positions[0].keys[k])}}}}}};
    expect["frames"].push_back(frame);
  }
  std::ofstream(stem + ".expect.json") << expect.dump(1) << "\n";
  std::printf("wrote %s.glb, %s.gltf, %s.expect.json\n", stem.c_str(), stem.c_str(), stem.c_str());
  return 0;
}
