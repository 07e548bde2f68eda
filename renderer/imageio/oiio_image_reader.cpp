#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <ndrender/core/error.h>
#include <ndrender/imageio/oiio_image_reader.h>
#include <ndrender/imageio/oiio_message.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ndr {

namespace fs = std::filesystem;

namespace {

void describe(const OIIO::ImageSpec& spec, const std::string& format_name, FloatImage& image) {
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.depth = spec.depth;
  image.channel_names.assign(spec.channelnames.begin(), spec.channelnames.end());
  image.alpha_channel = spec.alpha_channel;
  image.z_channel = spec.z_channel;
  image.encoded = spec.format != OIIO::TypeDesc::FLOAT && spec.format != OIIO::TypeDesc::HALF &&
                  spec.format != OIIO::TypeDesc::DOUBLE;
  image.bits = static_cast<int>(spec.format.size() * 8);
  image.format_name = format_name;
}

[[noreturn]] void unreadable(const fs::path& path, const std::string& why) {
  throw InputError(
      SourceLocation{path.string(), 0, 0, {}},
      "cannot read the image: " +
          (why.empty() ? std::string("not an image OpenImageIO can read") : oiio_message(why)));
}

// Decodes every scanline, 64 rows at a time in the file's own pixel type (no conversion, and a
// bounded buffer whatever the frame's size).
bool decodes_completely(OIIO::ImageInput& in) {
  const OIIO::ImageSpec& spec = in.spec();
  constexpr int kRows = 64;
  std::vector<std::byte> rows(spec.scanline_bytes(true) * kRows);
  for (int y = spec.y; y < spec.y + spec.height; y += kRows) {
    const int end = std::min(y + kRows, spec.y + spec.height);
    if (!in.read_scanlines(0, 0, y, end, 0, 0, spec.nchannels, OIIO::TypeDesc::UNKNOWN,
                           rows.data())) {
      return false;
    }
  }
  return true;
}

}  // namespace

FloatImage oiio_read_image(const fs::path& path, bool header_only) {
  FloatImage image;
  if (header_only) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) unreadable(path, OIIO::geterror());
    describe(in->spec(), in->format_name(), image);
    return image;
  }
  OIIO::ImageBuf buf(path.string());
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) unreadable(path, buf.geterror());
  const OIIO::ImageSpec& spec = buf.spec();
  // The file's own sample type (the buffer holds float).
  const OIIO::ImageSpec& native = buf.nativespec();
  describe(native, std::string(buf.file_format_name()), image);
  image.pixels.resize(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.depth) *
                      std::size_t(spec.nchannels));
  if (!buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, image.pixels.data()))
    unreadable(path, buf.geterror());
  return image;
}

FrameReport oiio_check_frame(const fs::path& path, int width, int height, bool full_decode) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return {FrameStatus::kUnreadable, oiio_message(OIIO::geterror())};
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != width || spec.height != height) {
    return {FrameStatus::kWrongSize, std::to_string(spec.width) + "×" +
                                         std::to_string(spec.height) + " pixels, expected " +
                                         std::to_string(width) + "×" + std::to_string(height)};
  }
  if (!full_decode || std::string(in->format_name()) == "png") return {FrameStatus::kComplete, ""};
  if (!decodes_completely(*in)) {
    return {FrameStatus::kUndecodable, oiio_message(in->geterror())};
  }
  return {FrameStatus::kComplete, ""};
}

}  // namespace ndr
