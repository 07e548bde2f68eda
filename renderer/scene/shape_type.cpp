#include <ndrender/scene/shape_type.h>

#include <array>

namespace ndr {
namespace {

struct NamedType {
  ShapeType type;
  const char* name;
};
constexpr std::array<NamedType, 10> kTypes = {{{ShapeType::kHypercube, "hypercube"},
                                               {ShapeType::kSimplex, "simplex"},
                                               {ShapeType::kCrossPolytope, "cross-polytope"},
                                               {ShapeType::kCell24, "24-cell"},
                                               {ShapeType::kCell120, "120-cell"},
                                               {ShapeType::kCell600, "600-cell"},
                                               {ShapeType::kOff, "off"},
                                               {ShapeType::kMesh, "mesh"},
                                               {ShapeType::kPoints, "points"},
                                               {ShapeType::kGaussian, "gaussian"}}};

}  // namespace

std::optional<ShapeType> parse_shape_type(std::string_view name) {
  for (const NamedType& t : kTypes)
    if (name == t.name) return t.type;
  return std::nullopt;
}

std::string to_string(ShapeType type) {
  for (const NamedType& t : kTypes)
    if (t.type == type) return t.name;
  return "shape";
}

const std::vector<std::string>& shape_type_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const NamedType& t : kTypes) v.push_back(t.name);
    return v;
  }();
  return names;
}

bool is_named_shape(ShapeType type) {
  return type != ShapeType::kOff && type != ShapeType::kMesh && type != ShapeType::kPoints &&
         type != ShapeType::kGaussian;
}

bool is_4d_polytope(ShapeType type) {
  return type == ShapeType::kCell24 || type == ShapeType::kCell120 || type == ShapeType::kCell600;
}

}  // namespace ndr
