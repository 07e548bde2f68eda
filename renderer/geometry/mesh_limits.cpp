#include <ndrender/geometry/mesh_limits.h>

#include <algorithm>

namespace ndr {

double estimated_bytes(const MeshSize& size, int n) {
  return size.vertices * (16.0 * n + 16) + size.edges * 8 +
         std::min(size.edges, kPreparedEdges) * kPreparedStrokeBytes;
}

}  // namespace ndr
