#pragma once
// The parsed motion keys beyond the paper's keyed poses (scenes/README.md, Keys, Easing, Spins
// and loops, Tours): plain data with source locations, as SceneDescription holds them; built by
// motion_builder.h.

#include <ndrender/core/error.h>

#include <optional>
#include <string>
#include <vector>

namespace ndr {

// "ease": a name ("smooth", …) or a cubic Bézier [x1, y1, x2, y2].
struct EaseDescription {
  SourceLocation where;
  std::optional<std::string> name;
  std::vector<double> bezier;  // when name is empty: the numbers as written
};

// [i, j, angle]: a relative turn's plane (angle in degrees) or a spin's plane (angle in turns).
struct PlaneAngleDescription {
  SourceLocation where;
  long long i = 0, j = 0;
  SourceLocation i_where, j_where;
  double angle = 0;
};

struct PlaneAngleListDescription {
  SourceLocation where;
  std::vector<PlaneAngleDescription> planes;
};

}  // namespace ndr
