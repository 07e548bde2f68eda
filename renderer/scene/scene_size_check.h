#pragma once
// SceneSizeCheck: the size limits of scene_limits.h applied while a scene is built: each shape
// alone, then with the objects before it (BuildState::total), so that a scene of many large
// objects stops at the one that overflows, before generating it. The sizes of the generated
// polytopes and Gaussians are known from the description, so their running total is checked
// before anything is generated at all.

#include <ndrender/scene/build_state.h>

#include <optional>
#include <string>

namespace ndr {

// Whether a mesh of `size` in n dimensions is within the edge, vertex and memory limits.
bool fits(const MeshSize& size, int n);
// InputError at `where` unless `size` fits; what: "a 24-cube has", "the objects up to this one
// have"; hint: appended to "expected a smaller shape".
void check_size(const MeshSize& size, int n, const SourceLocation& where, const std::string& what,
                const std::string& hint = "");
// A shape of `size` alone (label: "a 5-cube", "the OFF file"), then with the objects so far.
void check_generated_size(const BuildState& state, const MeshSize& size,
                          const ShapeDescription& shape, const std::string& label);
// The running total of the shapes whose sizes the description gives, before generating any.
void check_predicted_sizes(const BuildState& state);
// The size of the n-D polytopes (hypercube, simplex, cross-polytope); nullopt for other shapes.
std::optional<MeshSize> polytope_size(ShapeType type, int n);

}  // namespace ndr
