// libFuzzer: the matrix text reader (math/matrix_io.h) on any bytes, and what `interp rotation`
// does next with a matrix that passes: the rotation check and a power of the rotation.
#include <ndrender/math/matrix_io.h>
#include <ndrender/math/rotation_check.h>
#include <ndrender/math/rotation_power.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ndr::fuzz::accept_input_errors([&] {
    const Eigen::MatrixXd m =
        ndr::parse_matrix_text(std::string(ndr::fuzz::bytes_of(data, size)), "fuzz.txt");
    ndr::check_rotation(m);
    const Eigen::MatrixXd half = ndr::RotationPower(m).power(0.5);
    ndr::fuzz::require(half.rows() == m.rows() && half.allFinite());
  });
  return 0;
}
