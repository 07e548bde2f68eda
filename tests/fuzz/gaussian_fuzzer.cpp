// libFuzzer: the Gaussian file reader (math/gaussian_io.h), which takes a path: each input is
// written to a scratch file first.
#include <ndrender/math/gaussian_io.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static ndr::fuzz::ScratchFile file("fuzz_gaussian.json");
  const auto& path = file.write(ndr::fuzz::bytes_of(data, size));
  ndr::fuzz::accept_input_errors([&] {
    const ndr::Gaussian g = ndr::read_gaussian_file(path);
    ndr::fuzz::require(g.mean.allFinite());
  });
  return 0;
}
