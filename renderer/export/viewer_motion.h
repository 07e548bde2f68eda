#pragma once
// viewer_motion: a pose path (math/pose_path.h) as the HTML viewer's page evaluates it, so that
// the page's pose at frame N is the renderer's to rounding (html_exporter.h).
//
// A piecewise geodesic (the paper's eq. 13, with relative turns, easing and a spin) goes into the
// page as its keys and, per segment a → b, the decomposition the C++ side computes once:
//   absolute key b:  the rotating planes of R_{a→b} = R_b R_aᵀ (RotationPower: the basis B, n × 2p,
//                    and the angles θ, p), so that R(x) = R_a + B·(R′(xθ) − I)·(Bᵀ R_a);
//   relative key b:  the planes of its generator L (RelativeTurn: B and ω), R(x) = exp(x·L)·R_a in
//                    the same form;
// with x = ease((t − t_a)/(t_b − t_a)) and the translation (1 − x)·p_a + x·p_b, holding outside
// the keys; a spin multiplies from the left by exp((t/P)·S) in the same low-rank form. The page
// evaluates that at any real t, exactly as PosePath::at does.
//
// A spline path (Catmull-Rom, B-spline) goes in as its poses at the frames [first, last]: the page
// shows those frames exactly and holds the nearest frame in between.
//
// JSON: null for the identity; {"keys": [{"t", "R", "T", "ease"}], "segments": [{"B", "angles"}],
// "spin": {"B", "angles", "period"}} or {"first", "count", "R", "T"} (per frame); matrices are
// row-major float64 arrays in the blob (viewer_blob.h) ("R" n×n, "B" n×2p), translations float64
// arrays.

#include <ndrender/export/viewer_blob.h>
#include <ndrender/math/pose_path.h>

#include <nlohmann/json.hpp>

namespace ndr {

// Whether the page can evaluate `path` at any t from its keys (a piecewise geodesic).
bool viewer_evaluates(const PosePath& path);

// `path` of dimension n; per-frame poses for frames [first, last] when the page cannot evaluate
// it from its keys.
nlohmann::ordered_json viewer_path(const PosePath& path, int n, int first, int last,
                                   ViewerBlob& blob);

}  // namespace ndr
