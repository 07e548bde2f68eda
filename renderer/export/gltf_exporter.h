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
// Edges as geometry (--edges tubes|ribbons): each edge a–b becomes, at every key, triangles
// around its 3-D segment whose radius at each end is `edge_radius_px` pixels of ndrender's
// picture (pixels_to_world, pov_camera.h: ρ = r·w/(s·f), w the end's distance from the last eye),
// so that from the glTF camera they are as wide as the rasteriser's strokes. The cross-section's
// first axis is n₁ = u × v / |u × v| (u the edge's direction, v the view direction from the eye to
// the edge's middle; orthographic: v = z), n₂ = u × n₁: it turns with the edge and the view,
// never flips between keys, so the morph between two keys does not twist the tube. A tube is an
// open prism of kGltfTubeSides sides (2·sides vertices, 2·sides triangles); a ribbon a quad
// a ± ρ_a·n₁, b ± ρ_b·n₁ facing the eye (2 triangles). Morph targets move their vertices like
// any others; between keys the cross-section is the chord between the keys' sections (exact at
// keys). The colour is each end's depth-cued edge colour. Materials of triangles are
// double-sided.
//
// Faces (--faces): the object's FaceDrawing (face_drawing.h: its faces, which are the shrunk
// cells' faces in their cells' colours when the style draws cells) as a "faces" TRIANGLES
// primitive over its own vertex stream, each polygon
// triangulated once in n-D (polygon_triangulation.h); COLOR_0 is the depth-cued face colour with
// alpha × face_opacity, so the material is BLEND. Morph targets as for lines.
//
// Camera: a perspective (orthographic) camera node at ndrender's last eye, (0, 0, d₃) in glTF
// axes, looking at the picture's centre, i.e. along the ray through the framing's centre c,
// (c_x, c_y, −f) (orthographic: along −z from (c_x/f, c_y/f, in front of everything));
// yfov = 2·atan(H/(2·s·f)), aspectRatio = W/H (orthographic: xmag = W/(2·s·f), ymag = H/(2·s·f)).
// With c = 0 (a framing centred on the eye's axis, as for the symmetric polytopes) the viewer's
// picture is ndrender's exactly; otherwise glTF has no off-centre window, so the camera is turned
// towards c instead, which shows every point on its own ray (no parallax) but on a plane tilted by
// atan(|c|/f): ExportGltf's three.js check states the error in pixels.
// znear and zfar are half the nearest and twice the farthest distance along the view of any
// exported vertex.
//
// extras: the glTF scene has n, the source scene, fps, the frame range, the keyed frames and the
// axis convention; each node has its object's name and counts.
//
// Limits (InputError, exit 2, nothing written): every vertex must be in front of the eyes of the
// steps n … 4 at every keyed frame (a glTF vertex cannot disappear), and the binary data must fit
// kMaxGltfBufferBytes (1 GiB) — the message states what the scene needs.

#include <ndrender/export/line_animation.h>
#include <ndrender/export/view_3d.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/scene/scene.h>

#include <filesystem>
#include <optional>
#include <vector>

namespace ndr {

inline constexpr int kDefaultGltfMaxKeys = 128;
inline constexpr int kGltfTubeSides = 8;      // a tube's cross-section: a regular octagon
inline constexpr int kMaxGltfMaxKeys = 4096;  // 4096² weights = 64 MiB: the most --max-keys allows

// How edges go into the file: LINES (1 px wide in WebGL, not rendered by Blender), or real
// triangles that viewers draw with their width.
enum class GltfEdges { kLines, kTubes, kRibbons };

struct GltfExportOptions {
  std::optional<FrameRange> frames;  // default: the whole animation
  int max_keys = kDefaultGltfMaxKeys;
  KeyInterpolation interpolation = KeyInterpolation::kLinear;
  GltfEdges edges = GltfEdges::kLines;
  double edge_radius_px = 0;  // tubes and ribbons: radius in pixels (0: half the edge width)
  bool faces = false;         // the faces and cells the style draws (face_drawing.h)
};

// The keyed frames of [first, last] under a cap of max_keys (≥ 2 when last > first): every frame,
// or an even sample with the first and the last.
std::vector<int> gltf_key_frames(int first, int last, int max_keys);

// ndrender's 3-D view → glTF axes: (y_1, y_2, −y_3).
inline Eigen::Vector3f gltf_from_view3(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(-p.z())};
}

LineAnimation build_line_animation(const View3d& view, const GltfExportOptions& options);

// The camera of the header comment, for the exported positions of `animation`.
GltfCamera gltf_camera(const View3d& view, const LineAnimation& animation);

// Loads nothing: exports an already built scene to `path` (.glb or .gltf), atomically.
void export_gltf(const Scene& scene, const std::filesystem::path& path,
                 const GltfExportOptions& options = {});

}  // namespace ndr
