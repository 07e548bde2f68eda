#pragma once
// The size limits of meshes, and what a mesh costs. A mesh beyond a limit is refused before
// anything is generated or read for it, with the limit and the cost in the message; the scene's
// limits (scene/scene_limits.h) build on these.
//
// Memory model of a mesh (per object, bytes): V·(16·n + 16) + E·40 —
//   the mesh (8n per vertex coordinate set, 8 per edge), the per-frame transformed vertices
//   (another 8n), their projections and depths (16 per vertex), and the rasteriser's per-edge
//   work (about 32 per edge). The 20-cube (1 048 576 vertices, 10 485 760 edges) comes to about
//   0.72 GiB; the 22-cube (4.2 M vertices, 46 M edges) would be 3.2 GiB and is refused.

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

inline constexpr double kMaxEdges = 50'000'000;             // all objects together
inline constexpr double kMaxVertices = 16'777'216;          // 2²⁴, all objects together
inline constexpr double kMaxSceneBytes = 2.0 * (1u << 30);  // 2 GiB, the memory models

// The model above for a mesh of `size` in n-D.
double estimated_bytes(const MeshSize& size, int n);

}  // namespace ndr
