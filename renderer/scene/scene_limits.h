#pragma once
// SceneLimits: how large a scene may be, and what it costs. A scene beyond a limit is refused
// before anything is generated, with the limit and the cost in the message.
//
// Memory model (per object, bytes): V·(16·n + 16) + E·40 —
//   the mesh (8n per vertex coordinate set, 8 per edge), the per-frame transformed vertices
//   (another 8n), their projections and depths (16 per vertex), and the rasteriser's per-edge
//   work (about 32 per edge). The 20-cube (1 048 576 vertices, 10 485 760 edges) comes to about
//   0.72 GiB; the 22-cube (4.2 M vertices, 46 M edges) would be 3.2 GiB and is refused.

#include <cstdint>
#include <string>

#include "geometry/wire_mesh.h"

namespace ndr {

struct Scene;

inline constexpr int kMinDim = 2;
inline constexpr int kMaxDim = 64;
inline constexpr double kMaxEdges = 50'000'000;             // all objects together
inline constexpr double kMaxVertices = 16'777'216;          // 2²⁴, all objects together
inline constexpr double kMaxSceneBytes = 2.0 * (1u << 30);  // 2 GiB, the memory model above
inline constexpr int kMaxImageSide = 16384;
inline constexpr double kMaxPixels = 8192.0 * 8192.0;  // a 1 GiB float RGBA framebuffer
inline constexpr int kMaxFrames = 1'000'000;

double estimated_bytes(const MeshSize& size, int n);
// "1.9 GiB", "731 MiB", "12 KiB"
std::string format_bytes(double bytes);
// "201 326 592" (thin spaces would be nicer, but terminals differ: plain spaces)
std::string format_count(double count);

struct SceneCost {
  double vertices = 0, edges = 0, trail_dots = 0;
  double bytes = 0;       // the memory model above, for the whole scene
  double edge_draws = 0;  // edges × frames, for the whole animation
};
SceneCost estimate_cost(const Scene& scene);

}  // namespace ndr
