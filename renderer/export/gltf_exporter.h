#pragma once
// GltfExporter: `ndrender export gltf SCENE -o FILE.glb|FILE.gltf`: the scene's animation as a
// glTF 2.0 line mesh that three.js, Blender and any glTF viewer play as they are.
//
// Geometry: the projection chain stops at 3-D (view_3d.h); glTF's axes are (x, y, z) =
// (y_1, y_2, −y_3), so a viewer's default camera on the +z axis looking down −z sees what
// ndrender's last eye sees (ndrender's eye sits at y_3 = −d_3, i.e. glTF z = +d_3). Per object:
// one node and mesh with
//   - "edges": LINES over the mesh's vertices, COLOR_0 = the rasteriser's depth-cued edge colour
//     at each end (the viewer interpolates along the edge, as the rasteriser does);
//   - "vertices": POINTS with the depth-cued vertex colour (when the style draws vertex dots);
//   - "trail k": POINTS, one per trail dot the animation ever shows (every `every`-th frame of
//     each trail vertex); a dot not shown at a key (not yet reached, or older than `length`) sits
//     on its vertex's current position, hidden under it, so the trail grows out of the vertex.
// Gaussians are objects like any other: their template (axes and ellipses) is mapped per frame by
// μ(t), E(t), λ(t) before the chain (view_transform.h), so the ellipsoid's motion, turning and
// stretching all end up in the morph targets.
//
// Animation — the documented choice: morph targets with a `weights` track (gltf_writer.h), one
// target per KEYED frame. Every frame is keyed while the animation has at most `max_keys` frames
// (default 128); a longer one is sampled at max_keys evenly spaced frames, first and last
// included (frame_i = first + round(i·(last − first)/(K − 1))), and LINEAR interpolation
// cross-fades between the keys, so playback is smooth and exact at every key. Why a cap: the
// weights output is keys × targets = K·(K−1) floats (K² growth: 128 keys → 64 KB, 1000 → 4 MB),
// every target stores every vertex again, and three.js spends a vertex-shader uniform per target
// (`morphTargetInfluences[]`): WebGL 2 only guarantees 256 vertex uniform vectors, so ~128
// targets play everywhere. Key k is at time (frame_k − first)/fps, so the clip lasts
// (last − first)/fps seconds. STEP interpolation (--step) holds each key instead.
//
// extras: the glTF scene has n, the source scene, fps, the frame range, the keyed frames and the
// axis convention; each node has its object's name and counts.
//
// Limits (InputError, exit 2, nothing written): every vertex must be in front of the eyes of the
// steps n … 4 at every keyed frame (a glTF vertex cannot disappear), and the binary data must fit
// kMaxGltfBufferBytes (1 GiB) — the message states what the scene needs.

#include <filesystem>
#include <optional>
#include <vector>

#include "export/line_animation.h"
#include "export/view_3d.h"
#include "farm/frame_selection.h"
#include "scene/scene.h"

namespace ndr {

inline constexpr int kDefaultGltfMaxKeys = 128;
inline constexpr int kMaxGltfMaxKeys = 4096;  // 4096² weights = 64 MiB: the most --max-keys allows

struct GltfExportOptions {
  std::optional<FrameRange> frames;  // default: the whole animation
  int max_keys = kDefaultGltfMaxKeys;
  KeyInterpolation interpolation = KeyInterpolation::kLinear;
};

// The keyed frames of [first, last] under a cap of max_keys (≥ 2 when last > first): every frame,
// or an even sample with the first and the last.
std::vector<int> gltf_key_frames(int first, int last, int max_keys);

// ndrender's 3-D view → glTF axes: (y_1, y_2, −y_3).
inline Eigen::Vector3f gltf_from_view3(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(-p.z())};
}

LineAnimation build_line_animation(const View3d& view, const GltfExportOptions& options);

// Loads nothing: exports an already built scene to `path` (.glb or .gltf), atomically.
void export_gltf(const Scene& scene, const std::filesystem::path& path,
                 const GltfExportOptions& options = {});

}  // namespace ndr
