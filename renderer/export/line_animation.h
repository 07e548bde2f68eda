#pragma once
// LineAnimation: an n-D animation after the projection chain has stopped at 3-D (method.md §3,
// eqs. 14–15 without the last step 3 → 2), as plain data for the glTF writer.
//
// Each mesh is a set of vertex streams keyed at K key frames:
//   positions: K matrices 3×P  (glTF axes: right-handed, +y up, the viewer looking along −z),
//   colours:   K matrices 4×P  (linear RGBA, straight alpha, depth cue already applied),
//              or a single matrix when the colour does not change over the animation,
// and primitives that draw a stream pair as LINES (index pairs), POINTS (every vertex) or
// TRIANGLES (index triples: faces, and edges turned into tubes or ribbons).
// The glTF writer encodes key k as morph target k (delta from key 0) and plays the targets with
// a `weights` track at the key times (see gltf_writer.h for the encoding).

#include <Eigen/Dense>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

// One vertex stream of a mesh: the 3-D position of each vertex at every key.
struct KeyedPositions {
  std::vector<Eigen::Matrix3Xf> keys;  // K entries, each 3×P
};

// The colour of each vertex at every key, or one entry for a colour that never changes.
struct KeyedColors {
  std::vector<Eigen::Matrix4Xf> keys;  // K or 1 entries, each 4×P (linear RGBA)
};

enum class LineMode { kLines, kPoints, kTriangles };

struct LinePrimitive {
  std::string name;  // "edges", "vertices", "trail 0", …: kept in the primitive's extras
  LineMode mode = LineMode::kLines;
  int positions = 0;  // index into LineMesh::positions
  int colors = 0;     // index into LineMesh::colors; same vertex count as the positions
  std::vector<std::uint32_t> indices;  // kLines: pairs; kTriangles: triples; kPoints: empty = all
};

struct LineMesh {
  std::string name;
  std::vector<KeyedPositions> positions;
  std::vector<KeyedColors> colors;
  std::vector<LinePrimitive> primitives;
  nlohmann::json extras = nlohmann::json::object();  // copied to the node's extras
};

enum class KeyInterpolation {
  kLinear,  // cross-fades between consecutive keys: exact at the keys, smooth in between
  kStep,    // holds each key until the next: exact frames, no in-betweens
};

// The viewer's camera, as glTF stores it: a node at `position` turned by `rotation` (x, y, z, w),
// looking along its own −z with +y up. Perspective: yfov (radians), aspect = W/H, znear > 0,
// zfar (0: infinite). Orthographic: xmag, ymag (half the visible width and height), znear ≥ 0,
// zfar > znear.
struct GltfCamera {
  bool perspective = true;
  double yfov = 0.8, aspect = 1, xmag = 1, ymag = 1, znear = 0.01, zfar = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d rotation{0, 0, 0, 1};
  std::string name = "camera";
};

struct LineAnimation {
  std::vector<LineMesh> meshes;
  std::vector<double> key_times;  // seconds, strictly increasing; K ≥ 1 entries
  std::vector<int> key_frames;    // the scene frame of each key (same length), for extras
  KeyInterpolation interpolation = KeyInterpolation::kLinear;
  std::string animation_name = "animation";
  std::optional<GltfCamera> camera;                  // a camera node when set
  nlohmann::json extras = nlohmann::json::object();  // copied to the glTF scene's extras
};

}  // namespace ndr
