#pragma once
// ShapeType: the kinds of shape a scene object can be ("shape": "hypercube" or {"type": …}),
// parsed once from the scene's string, so that the builder dispatches on the enum.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ndr {

enum class ShapeType {
  kHypercube,
  kSimplex,
  kCrossPolytope,
  kCell24,
  kCell120,
  kCell600,
  kOff,
  kMesh,
  kPoints,
  kGaussian,
};

std::optional<ShapeType> parse_shape_type(std::string_view name);
std::string to_string(ShapeType type);
// Every name, in the order scenes/README.md lists them.
const std::vector<std::string>& shape_type_names();
// The shapes fully given by their name ("shape": "hypercube"); the others need an object with
// their parameters (a file, vertices and edges, a Gaussian's keys).
bool is_named_shape(ShapeType type);
// The polytopes that exist only in 4-D.
bool is_4d_polytope(ShapeType type);

}  // namespace ndr
