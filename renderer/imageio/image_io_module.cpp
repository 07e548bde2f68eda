// The image I/O module's entry point (encode/image_io_api.h): the table of functions, each
// catching what the OpenImageIO code throws and handing it back as an ImageIoFailure.

#include <ndrender/encode/image_io_api.h>
#include <ndrender/imageio/oiio_frame_writer.h>
#include <ndrender/imageio/oiio_gif_writer.h>
#include <ndrender/imageio/oiio_image_reader.h>

#include <exception>

namespace ndr {
namespace {

template <class F>
void guarded(ImageIoFailure& failure, F&& f) noexcept {
  failure = {};
  try {
    f();
  } catch (const InputError& e) {
    failure.kind = ImageIoFailure::Kind::kInput;
    failure.code = e.code();
    failure.what = e.what();
    failure.where = e.where();
    failure.message = e.message();
  } catch (const OutputError& e) {
    failure.kind = ImageIoFailure::Kind::kOutput;
    failure.code = e.code();
    failure.what = e.what();
    failure.path = e.path();
    failure.message = e.message();
  } catch (const Error& e) {
    failure.kind = ImageIoFailure::Kind::kOther;
    failure.code = e.code();
    failure.what = e.what();
  } catch (const std::exception& e) {
    failure.kind = ImageIoFailure::Kind::kOther;
    failure.code = ExitCode::kInternal;
    failure.what = std::string("image I/O module: ") + e.what();
  } catch (...) {
    failure.kind = ImageIoFailure::Kind::kOther;
    failure.code = ExitCode::kInternal;
    failure.what = "image I/O module: unknown exception";
  }
}

const ImageIoApi kApi = {
    kImageIoApiVersion,
    sizeof(ImageIoApi),
    [](const Framebuffer& fb, const std::filesystem::path& target, const FrameFileOptions& options,
       ImageIoFailure& failure) {
      guarded(failure, [&] { oiio_write_frame(fb, target, options); });
    },
    [](const std::filesystem::path& path, bool header_only, FloatImage& image,
       ImageIoFailure& failure) {
      guarded(failure, [&] { image = oiio_read_image(path, header_only); });
    },
    [](const std::filesystem::path& path, int width, int height, bool full_decode,
       FrameReport& report, ImageIoFailure& failure) {
      guarded(failure, [&] { report = oiio_check_frame(path, width, height, full_decode); });
    },
    [](const std::vector<std::filesystem::path>& frames, const std::filesystem::path& target,
       double fps, int max_size, ImageIoFailure& failure) {
      guarded(failure, [&] { oiio_write_gif_preview(frames, target, fps, max_size); });
    },
};

}  // namespace
}  // namespace ndr

extern "C" __attribute__((visibility("default"))) const ndr::ImageIoApi* ndrender_image_io_api() {
  return &ndr::kApi;
}
