#pragma once
// GltfWriter: encode a LineAnimation (3-D line meshes keyed over time) as glTF 2.0 and write it
// atomically as .glb (binary) or .gltf (JSON with the buffer embedded as a data: URI), chosen by
// the file's extension.
//
// Encoding (what viewers such as three.js and Blender play without any extra step):
//  - every mesh becomes one node; each primitive is LINES (mode 1, edge index pairs), POINTS
//    (mode 0) or TRIANGLES (mode 4, index triples), always with `mode` set;
//  - POSITION is key 0; COLOR_0 (float RGBA) carries the colour of key 0 with the depth cue baked
//    in; the material is KHR_materials_unlit (BLEND when some alpha is below 1; double-sided for
//    TRIANGLES, which have no front);
//  - the camera, when the animation has one, is a node after the mesh nodes with the camera's
//    translation and rotation; the weights channels target the mesh nodes only;
//  - the animation is morph targets: key j ≥ 1 becomes target j−1 with the displacement
//      ΔP_j = P_j − P_0  (and ΔC_j = C_j − C_0 as a COLOR_0 target when the colour changes),
//    so that P(w) = P_0 + Σ_j w_j ΔP_j. A `weights` track holds, at key time t_k, the one-hot
//    vector e_{k−1} (all zeros at t_0). With LINEAR interpolation the weights cross-fade between
//    neighbouring keys, which moves every vertex on the straight chord between two keys; with
//    STEP each key holds until the next. The sampler output therefore has K·(K−1) floats
//    (keys × targets, as glTF requires), which grows as K²: callers cap K (gltf_exporter.h);
//  - min/max are written on every POSITION accessor, morph targets included, and on the time
//    accessor (the validator requires both); the target names go to mesh.extras.targetNames.
//
// Throws InputError for data the format cannot hold (sizes, inconsistent streams) and
// OutputError for a bad or unwritable path. Library code: never prints.

#include <ndrender/export/line_animation.h>

#include <cstddef>
#include <filesystem>

namespace tinygltf {
class Model;
}

namespace ndr {

// The largest binary buffer the writer produces. GLB stores chunk lengths as uint32 (4 GiB);
// a .gltf embeds the buffer as base64 (4/3 larger) in one JSON string, and tinygltf holds the
// model and its serialisation in memory at once, so 1 GiB keeps the peak around 3–4 GiB.
inline constexpr std::size_t kMaxGltfBufferBytes = std::size_t{1} << 30;

// Memory while a file is made, per byte of its binary data (measured with /usr/bin/time on
// 12- and 14-cubes as tubes, 10 keys: 3.0 and 6.0, plus a margin): a .glb holds the line
// animation, the model's buffer and the file's bytes (about 3×); a .gltf also holds the buffer's
// base64 three times over (tinygltf's string, its JSON value and the JSON text: about 6×). The
// export is refused when that passes the memory limit of renders, kMaxSceneBytes
// (geometry/mesh_limits.h).
inline constexpr double kGlbPeakBytesPerByte = 3.2;
inline constexpr double kGltfPeakBytesPerByte = 6.3;
// The memory write_gltf() needs to write `binary_bytes` of data to `path` (.glb or .gltf).
double gltf_peak_bytes(std::size_t binary_bytes, const std::filesystem::path& path);

// Bytes of binary data that write_gltf() will produce for `animation` (before any padding of a
// few bytes per view). Lets callers refuse a scene before computing it all.
std::size_t gltf_buffer_bytes(const LineAnimation& animation);

// Builds the glTF model in memory (for tests and for write_gltf).
void build_gltf_model(const LineAnimation& animation, tinygltf::Model& model);

// Checks an output path before any work: it ends in .glb or .gltf (InputError), is not a folder,
// and its folder exists and is writable (OutputError).
void check_gltf_output_path(const std::filesystem::path& path);

// Writes `animation` to `path` (.glb or .gltf, case-insensitive), through a temporary file that
// is renamed into place only when complete.
void write_gltf(const LineAnimation& animation, const std::filesystem::path& path);

}  // namespace ndr
