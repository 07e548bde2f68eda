#pragma once
// The sizes a mesh file (OFF, point set) may declare: the mesh limits (geometry/mesh_limits.h),
// checked as soon as a count is known and before anything is allocated for it, so that a file of
// a few bytes cannot ask for gigabytes.

#include <ndrender/core/error.h>

#include <string>

namespace ndr {

// Throws InputError at `where` if `count` n-D vertices (`noun`: "vertices", "points") are more
// than the renderer's vertex limit, or would alone take more than the scene's memory limit.
void check_declared_vertices(unsigned long long count, int dim, const std::string& noun,
                             const SourceLocation& where);

// Throws InputError at `where` if `count` edges (or faces, each of which is drawn as edges) are
// more than the renderer's edge limit.
void check_declared_edges(unsigned long long count, const std::string& noun,
                          const SourceLocation& where);

}  // namespace ndr
