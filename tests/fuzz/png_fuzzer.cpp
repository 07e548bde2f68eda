// libFuzzer: the PNG check (encode/png_structure.h) on any bytes, checked against libpng itself.
//
// The check promises that a PNG it passes decodes, so that a damaged file never reaches libpng:
// for every input with the PNG signature that it passes, OpenImageIO (libpng) must decode every
// pixel; a pass that libpng then refuses is a bug (abort). A refusal must be one line.
#include <OpenImageIO/imageio.h>
#include <ndrender/encode/png_structure.h>

#include <vector>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static ndr::fuzz::ScratchFile file("frame.png");
  const std::filesystem::path& path = file.write(ndr::fuzz::bytes_of(data, size));
  const auto problem = ndr::png_structure_problem(path);
  if (problem) {
    ndr::fuzz::require(!problem->empty() && problem->find('\n') == std::string::npos);
    return 0;
  }
  constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size < 8 || !std::equal(kSignature, kSignature + 8, data)) return 0;  // not a PNG
  auto in = OIIO::ImageInput::open(path.string());
  ndr::fuzz::require(in != nullptr);
  const OIIO::ImageSpec& spec = in->spec();
  // The check allows sides up to libpng's 1 000 000; decode only what fits a fuzzer's memory.
  if (spec.image_bytes() > (std::size_t(64) << 20)) return 0;
  std::vector<unsigned char> pixels(spec.image_bytes());
  ndr::fuzz::require(
      in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UNKNOWN, pixels.data()));
  return 0;
}
