#pragma once
// GaussianEllipsoidTemplate: the unit wireframe that draws an n-D Gaussian's equal-density
// hyper-ellipsoid (method.md §4). It lives in the Gaussian's principal frame: the renderer maps a
// template point u to μ + E·diag(s·√λ)·u (scene.h, SceneObject::gaussian), which turns
//   - the n principal axes, segments from −e_k to +e_k, into the ellipsoid's axes, and
//   - the C(n,2) unit circles in the planes (e_i, e_j), i < j, each a closed polygon of
//     `segments` edges, into the ellipses where the ellipsoid meets its principal planes.
//
// Layout (so that trails can name vertices): vertex 2k is +e_k and vertex 2k+1 is −e_k; then each
// circle (i, j), in order (0,1), (0,2), …, (n−2,n−1), adds its segments − 4 points that are not
// axis ends, at angles 2πm/segments, m = 1 … segments−1 except the quarter turns. The circle
// passes through +e_i, +e_j, −e_i, −e_j, which it shares with the axes.
// Counts: 2n + C(n,2)·(segments − 4) vertices, n + C(n,2)·segments edges.

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

constexpr int kDefaultEllipseSegments = 64;  // a 64-gon is within 0.12 % of the circle's radius

MeshSize gaussian_ellipsoid_template_size(int n, int segments);
// segments: a multiple of 4, ≥ 4 (so that every circle passes through its four axis ends).
WireMesh make_gaussian_ellipsoid_template(int n, int segments = kDefaultEllipseSegments);

}  // namespace ndr
