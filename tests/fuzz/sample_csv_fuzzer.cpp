// libFuzzer: the CSV reader of the Gaussian experiment (experiment/sample_set.h) on any bytes.
#include <ndrender/experiment/sample_set.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ndr::fuzz::accept_input_errors([&] {
    const ndr::SampleSet set = ndr::parse_csv_samples(ndr::fuzz::bytes_of(data, size), "fuzz.csv");
    ndr::fuzz::require(set.samples.rows() > 0 && set.samples.allFinite());
  });
  return 0;
}
