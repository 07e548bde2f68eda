#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <ndrender/core/error.h>
#include <ndrender/core/srgb.h>
#include <ndrender/encode/png_structure.h>
#include <ndrender/imageio/atomic_image_output.h>
#include <ndrender/imageio/oiio_gif_writer.h>
#include <ndrender/imageio/oiio_message.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace ndr {

namespace fs = std::filesystem;

namespace {

// A frame file as linear RGB float (alpha folded in: colour over black).
OIIO::ImageBuf read_linear_rgb(const fs::path& path) {
  if (const auto problem = png_structure_problem(path)) {
    throw InputError(SourceLocation{path.string(), 0, 0, {}},
                     "cannot read this frame for the GIF preview: " + *problem);
  }
  OIIO::ImageBuf in(path.string());
  // PNG → 16-bit integers (8-bit data expands exactly), decoded through a table; EXR → float.
  const bool encoded =
      in.spec().format != OIIO::TypeDesc::FLOAT && in.spec().format != OIIO::TypeDesc::HALF;
  if (!in.read(0, 0, true, encoded ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::FLOAT) ||
      in.spec().nchannels < 3) {
    throw InputError(SourceLocation{path.string(), 0, 0, {}},
                     "cannot read this frame for the GIF preview: " + oiio_message(in.geterror()));
  }
  const OIIO::ImageSpec& spec = in.spec();
  OIIO::ImageBuf out(OIIO::ImageSpec(spec.width, spec.height, 3, OIIO::TypeDesc::FLOAT));
  static const std::vector<float> decode = [] {
    std::vector<float> table(65536);
    for (int i = 0; i < 65536; ++i) table[i] = srgb_decode(i / 65535.0f);
    return table;
  }();
  const int channels = spec.nchannels;
  const bool alpha = spec.alpha_channel >= 0 && channels >= 4;
  std::vector<float> row_out(std::size_t(spec.width) * 3);
  std::vector<std::uint16_t> row16(std::size_t(spec.width) * channels);
  std::vector<float> rowf(std::size_t(spec.width) * channels);
  for (int y = 0; y < spec.height; ++y) {
    const OIIO::ROI roi(0, spec.width, y, y + 1, 0, 1, 0, channels);
    if (encoded) {
      in.get_pixels(roi, OIIO::TypeDesc::UINT16, row16.data());
    } else {
      in.get_pixels(roi, OIIO::TypeDesc::FLOAT, rowf.data());
    }
    for (int x = 0; x < spec.width; ++x) {
      // PNG colour is straight: multiply by alpha to put it over black. EXR colour already is.
      const float a = alpha && encoded ? row16[x * channels + 3] / 65535.0f : 1.0f;
      for (int c = 0; c < 3; ++c) {
        const float v = encoded ? decode[row16[x * channels + c]] * a : rowf[x * channels + c];
        row_out[3 * x + c] = v;
      }
    }
    out.set_pixels(OIIO::ROI(0, spec.width, y, y + 1, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT,
                   row_out.data());
  }
  return out;
}

}  // namespace

void oiio_write_gif_preview(const std::vector<fs::path>& frames, const fs::path& target, double fps,
                            int max_size) {
  if (frames.empty())
    throw InputError(SourceLocation{target.string(), 0, 0, {}}, "no frames to assemble into a GIF");
  AtomicImageOutput file(target);
  OIIO::ImageSpec gif_spec;
  int source_width = 0, source_height = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    OIIO::ImageBuf linear = read_linear_rgb(frames[i]);
    if (i == 0) {
      source_width = linear.spec().width;
      source_height = linear.spec().height;
      const double shrink = std::min(1.0, double(max_size) / std::max(source_width, source_height));
      gif_spec = OIIO::ImageSpec(std::max(1, int(std::lround(source_width * shrink))),
                                 std::max(1, int(std::lround(source_height * shrink))), 3,
                                 OIIO::TypeDesc::UINT8);
      gif_spec.attribute("FramesPerSecond", static_cast<float>(fps));
      std::vector<OIIO::ImageSpec> specs(frames.size(), gif_spec);
      if (!file.output().open(file.open_name(), static_cast<int>(specs.size()), specs.data())) {
        file.fail("cannot open for writing");
      }
    } else {
      if (linear.spec().width != source_width || linear.spec().height != source_height) {
        throw InputError(SourceLocation{frames[i].string(), 0, 0, {}},
                         "frame size " + std::to_string(linear.spec().width) + "×" +
                             std::to_string(linear.spec().height) +
                             " differs from the first frame's " + std::to_string(source_width) +
                             "×" + std::to_string(source_height));
      }
      if (!file.output().open(file.open_name(), gif_spec, OIIO::ImageOutput::AppendSubimage)) {
        file.fail("cannot append a frame");
      }
    }
    OIIO::ImageBuf small = linear;
    if (gif_spec.width != source_width || gif_spec.height != source_height) {
      small = OIIO::ImageBufAlgo::resize(
          linear, "", 0, OIIO::ROI(0, gif_spec.width, 0, gif_spec.height, 0, 1, 0, 3));
    }
    const SrgbQuantizer& q = SrgbQuantizer::instance();
    std::vector<float> pixels(std::size_t(gif_spec.width) * gif_spec.height * 3);
    small.get_pixels(OIIO::ROI(0, gif_spec.width, 0, gif_spec.height, 0, 1, 0, 3),
                     OIIO::TypeDesc::FLOAT, pixels.data());
    std::vector<std::uint8_t> bytes(pixels.size());
    std::transform(pixels.begin(), pixels.end(), bytes.begin(),
                   [&](float v) { return q.to_uint8(v); });
    if (!file.output().write_image(OIIO::TypeDesc::UINT8, bytes.data())) {
      file.fail("cannot write frame " + std::to_string(i));
    }
  }
  file.commit();
}

}  // namespace ndr
