#pragma once
// viewer_data: everything the HTML viewer's page needs to draw a scene's frames as the renderer
// does (html_exporter.h), as one JSON object whose arrays are in a ViewerBlob (viewer_blob.h):
//
//   frames      the selected frames [first, last], the frame count, fps and loop;
//   image       size, background (linear light), anti-aliasing quality;
//   camera      the projection chain (eqs. 14-15: per step f, d and the near distance), the
//               framing of projection/framing.h (scale, centre, depth range: fitted over the
//               whole animation, so the page's frame N is the renderer's frame N) and the
//               camera's motion (viewer_motion.h);
//   objects     per object its n-D vertices (float32, or 16-bit quantised per coordinate for
//               more than kViewerQuantizeAbove vertices: x = low + q·step), edges, faces as
//               triangles (export/face_drawing.h), per-vertex and per-edge colours (a palette of
//               linear colours and an 8-bit index, or sRGB bytes when there are more than 256),
//               per-vertex radii, the style, trails, labels, the motion, and for a Gaussian its
//               template's per-frame map u ↦ μ + E·diag(s·√λ)·u (view_transform.h);
//   overlay     title, counter, axis glyph, legend and colour bar with the font size, margin and
//               text colour of overlay/overlay_layout.h.
//
// Per-frame data (spline poses, Gaussians) covers the selection and, for objects with trails,
// the frames their dots come from.

#include <ndrender/export/viewer_blob.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/scene/scene.h>

#include <nlohmann/json.hpp>

namespace ndr {

inline constexpr Eigen::Index kViewerQuantizeAbove = 16384;

// The data of `scene` for the frames `frames` (inclusive), its arrays put into `blob`.
nlohmann::ordered_json viewer_data(const Scene& scene, const FrameRange& frames, ViewerBlob& blob);

}  // namespace ndr
