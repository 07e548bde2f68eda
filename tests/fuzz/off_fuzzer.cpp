// libFuzzer: the OFF reader (geometry/off_reader.h) on any bytes.
#include "fuzz_support.h"
#include "geometry/off_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ndr::fuzz::accept_input_errors([&] {
    const ndr::OffPolytope off =
        ndr::parse_off(std::string(ndr::fuzz::bytes_of(data, size)), "fuzz.off");
    const auto vertices = static_cast<std::uint32_t>(off.mesh.vertices.cols());
    ndr::fuzz::require(off.mesh.vertices.allFinite());
    for (const ndr::Edge& e : off.mesh.edges)
      ndr::fuzz::require(e[0] < vertices && e[1] < vertices && e[0] != e[1]);
    for (const auto& face : off.faces) ndr::fuzz::require(face.size() >= 2);
  });
  return 0;
}
