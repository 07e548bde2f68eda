#pragma once
// LineAnimation: an n-D animation after the projection chain has stopped at 3-D (method.md §3,
// eqs. 14–15 without the last step 3 → 2), as plain data for the glTF writer.
//
// Each mesh is a set of vertex streams keyed at K key frames:
//   positions: K matrices 3×P  (glTF axes: right-handed, +y up, the viewer looking along −z),
//   colours:   K matrices 4×P  (linear RGBA, straight alpha, depth cue already applied),
//              or a single matrix when the colour does not change over the animation,
// and primitives that draw a stream pair as LINES (index pairs) or POINTS (every vertex).
// The glTF writer encodes key k as morph target k (delta from key 0) and plays the targets with
// a `weights` track at the key times (see gltf_writer.h for the encoding).

#include <Eigen/Dense>
#include <cstdint>
#include <nlohmann/json.hpp>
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

enum class LineMode { kLines, kPoints };

struct LinePrimitive {
  std::string name;  // "edges", "vertices", "trail 0", …: kept in the primitive's extras
  LineMode mode = LineMode::kLines;
  int positions = 0;  // index into LineMesh::positions
  int colors = 0;     // index into LineMesh::colors; same vertex count as the positions
  std::vector<std::uint32_t> indices;  // kLines: pairs of vertex indices; kPoints: empty = all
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

struct LineAnimation {
  std::vector<LineMesh> meshes;
  std::vector<double> key_times;  // seconds, strictly increasing; K ≥ 1 entries
  std::vector<int> key_frames;    // the scene frame of each key (same length), for extras
  KeyInterpolation interpolation = KeyInterpolation::kLinear;
  std::string animation_name = "animation";
  nlohmann::json extras = nlohmann::json::object();  // copied to the glTF scene's extras
};

}  // namespace ndr
