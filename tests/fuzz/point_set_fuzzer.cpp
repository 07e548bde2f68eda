// libFuzzer: the point-set reader (geometry/point_set_reader.h) on any bytes.
#include <ndrender/geometry/point_set_reader.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ndr::fuzz::accept_input_errors([&] {
    const Eigen::MatrixXd points =
        ndr::parse_point_set(std::string(ndr::fuzz::bytes_of(data, size)), "fuzz.csv");
    ndr::fuzz::require(points.rows() > 0 && points.cols() > 0 && points.allFinite());
  });
  return 0;
}
