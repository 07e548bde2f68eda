#include "scene/scene_limits.h"

#include <cmath>
#include <cstdio>

#include "scene/scene.h"

namespace ndr {

double estimated_bytes(const MeshSize& size, int n) {
  return size.vertices * (16.0 * n + 16) + size.edges * 40;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024 && u < 6) {
    bytes /= 1024;
    ++u;
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer,
                u == 0       ? "%.0f %s"
                : bytes < 10 ? "%.1f %s"
                             : "%.0f %s",
                bytes, units[u]);
  return buffer;
}

std::string format_count(double count) {
  if (count >= 1e18) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", count);
    return buffer;
  }
  std::string digits = std::to_string(static_cast<unsigned long long>(std::llround(count)));
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return out;
}

SceneCost estimate_cost(const Scene& scene) {
  SceneCost cost;
  for (const SceneObject& o : scene.objects) {
    const MeshSize size{static_cast<double>(o.mesh.vertices.cols()),
                        static_cast<double>(o.mesh.edges.size())};
    cost.vertices += size.vertices;
    cost.edges += size.edges;
    cost.bytes += estimated_bytes(size, scene.dim);
    for (const Trail& t : o.trails) {
      const int frames = t.length > 0 ? std::min(t.length, scene.animation.frame_count)
                                      : scene.animation.frame_count;
      cost.trail_dots +=
          static_cast<double>(t.vertices.size()) * std::ceil(frames / static_cast<double>(t.every));
    }
  }
  cost.edge_draws = cost.edges * scene.animation.frame_count;
  return cost;
}

}  // namespace ndr
