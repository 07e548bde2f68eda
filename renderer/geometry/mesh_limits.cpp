#include <ndrender/geometry/mesh_limits.h>

namespace ndr {

double estimated_bytes(const MeshSize& size, int n) {
  return size.vertices * (16.0 * n + 16) + size.edges * 40;
}

}  // namespace ndr
