// FrameCheck (frame_check.h): open, size-check and fully decode one frame through OpenImageIO.
#include "farm/frame_check.h"

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <system_error>
#include <vector>

namespace ndr {
namespace {

// OpenImageIO's messages may span lines (one per library layer); ours are one line.
std::string one_line(const std::string& text) {
  std::string line;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string part = text.substr(start, end - start);
    if (!part.empty()) line += (line.empty() ? "" : "; ") + part;
    start = end + 1;
  }
  return line.empty() ? std::string("unknown error") : line;
}

}  // namespace

std::optional<std::string> frame_problem(const std::filesystem::path& path, int width, int height) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::string("missing");
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return "cannot be read: " + one_line(OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != width || spec.height != height) {
    return "is " + std::to_string(spec.width) + "×" + std::to_string(spec.height) +
           " pixels, expected " + std::to_string(width) + "×" + std::to_string(height);
  }
  // Decode every pixel: a truncated file opens (the header is intact) and fails only here.
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(spec.image_pixels()) *
                                   static_cast<std::size_t>(spec.nchannels));
  const bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data());
  const std::string error = ok ? std::string() : in->geterror();
  in->close();
  if (!ok) return "cannot be decoded: " + one_line(error);
  return std::nullopt;
}

}  // namespace ndr
