// libFuzzer: the OFF reader (geometry/off_reader.h) on any bytes.
#include <ndrender/geometry/off_reader.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ndr::fuzz::accept_input_errors([&] {
    const ndr::OffPolytope off =
        ndr::parse_off(std::string(ndr::fuzz::bytes_of(data, size)), "fuzz.off");
    const auto vertices = static_cast<std::uint32_t>(off.mesh.vertices.cols());
    ndr::fuzz::require(off.mesh.vertices.allFinite());
    for (const ndr::Edge& e : off.mesh.edges)
      ndr::fuzz::require(e[0] < vertices && e[1] < vertices && e[0] != e[1]);
    const ndr::PolygonList& faces = off.mesh.faces;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      ndr::fuzz::require(faces[f].size() >= 2);
      for (const std::uint32_t v : faces[f]) ndr::fuzz::require(v < vertices);
    }
    for (std::size_t c = 0; c < off.mesh.cells.size(); ++c)
      for (const std::uint32_t f : off.mesh.cells[c]) ndr::fuzz::require(f < faces.size());
    // Colours: none, or one entry per element, each component in [0, 1].
    const auto colors = [](const std::vector<std::optional<ndr::OffColor>>& list,
                           std::size_t count) {
      ndr::fuzz::require(list.empty() || list.size() == count);
      for (const auto& c : list)
        if (c)
          for (const double x : {c->r, c->g, c->b}) ndr::fuzz::require(x >= 0 && x <= 1);
    };
    colors(off.vertex_colors, vertices);
    colors(off.face_colors, faces.size());
    colors(off.edge_colors, off.mesh.edges.size());
  });
  return 0;
}
