#pragma once
// The size limits of meshes, and what a mesh costs. A mesh beyond a limit is refused before
// anything is generated or read for it, with the limit and the cost in the message; the scene's
// limits (scene/scene_limits.h) build on these.
//
// Memory model of a mesh (per object, bytes): V·(16·n + 16) + E·8 + min(E, kPreparedEdges)·144 —
//   the mesh (8n per vertex coordinate set, 8 per edge), the per-frame transformed vertices
//   (another 8n), their projections and depths (16 per vertex), and the rasteriser's prepared
//   strokes, about kPreparedStrokeBytes an edge, which a frame without faces holds for at most
//   kPreparedEdges edges at a time (it draws them in passes, raster/tile_scheduler.h; a frame with
//   faces, in one pass, prepares them again tile by tile past that number). Measured (peak resident
//   size less the program and the framebuffer, one thread, 640×480): the 13- and 14-cube 7.9
//   and 15.9 MiB (150 bytes an edge), the 16- to 20-cube 46, 67, 110, 200 and 400 MiB; the model
//   gives 39, 64, 112, 215 and 435. The 22-cube (4.2 M vertices, 46 M edges) comes to about 1.8
//   GiB.

#include <ndrender/geometry/wire_mesh.h>

namespace ndr {

inline constexpr double kMaxEdges = 50'000'000;             // all objects together
inline constexpr double kMaxVertices = 16'777'216;          // 2²⁴, all objects together
inline constexpr double kMaxSceneBytes = 2.0 * (1u << 30);  // 2 GiB, the memory models
inline constexpr double kPreparedEdges = 1 << 17;  // a pass's strokes (TileScheduler::kPassStrokes)
inline constexpr double kPreparedStrokeBytes = 144;

// The model above for a mesh of `size` in n-D.
double estimated_bytes(const MeshSize& size, int n);

}  // namespace ndr
