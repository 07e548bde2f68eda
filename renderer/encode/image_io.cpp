#include <dlfcn.h>
#include <link.h>
#include <ndrender/encode/frame_report.h>
#include <ndrender/encode/image_io.h>

#include <memory>
#include <mutex>
#include <string>
#include <system_error>

namespace ndr {

namespace fs = std::filesystem;

namespace {

// The folder of the file that holds this code: the executable, or the shared object (the
// Python module) it was linked into.
fs::path own_folder() {
  Dl_info info{};
  link_map* map = nullptr;
  static const int marker = 0;
  if (dladdr1(&marker, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) == 0 || !map) {
    return {};
  }
  std::error_code ec;
  // The main program's link map has an empty name; /proc/self/exe is its real path.
  const fs::path file =
      map->l_name[0] == '\0' ? fs::read_symlink("/proc/self/exe", ec) : fs::path(map->l_name);
  if (ec) return {};
  return fs::weakly_canonical(fs::absolute(file, ec), ec).parent_path();
}

std::string quoted_list(const std::vector<fs::path>& paths) {
  std::string text;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (i > 0) text += i + 1 == paths.size() ? " and " : ", ";
    text += printable(paths[i].string(), 200);
  }
  return text;
}

using Entry = const ImageIoApi* (*)();

const ImageIoApi* checked(const ImageIoApi* api, const std::string& from) {
  if (!api || api->version != kImageIoApiVersion || api->size != sizeof(ImageIoApi)) {
    throw OutputError("the image I/O module " + from +
                      " is from another build of ndrender; rebuild or reinstall ndrender");
  }
  return api;
}

const ImageIoApi* load_module() {
  // Already in the process (a program linked with the module).
  if (void* linked = dlsym(RTLD_DEFAULT, "ndrender_image_io_api")) {
    return checked(reinterpret_cast<Entry>(linked)(), kImageIoModuleName);
  }
  const std::vector<fs::path> candidates = image_io_module_candidates();
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) continue;
    void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      throw OutputError("cannot load the image I/O module " + printable(candidate.string(), 200) +
                        ": " + printable(why ? why : "unknown error", 300));
    }
    void* entry = dlsym(handle, "ndrender_image_io_api");
    if (!entry) {
      throw OutputError("the image I/O module " + printable(candidate.string(), 200) +
                        " has no ndrender_image_io_api; rebuild ndrender");
    }
    return checked(reinterpret_cast<Entry>(entry)(), candidate.string());
  }
  throw OutputError(std::string("the image I/O module ") + kImageIoModuleName +
                    " (needed for EXR, TIFF, GIF and reading images) is missing: looked for " +
                    quoted_list(candidates) +
                    "; rebuild ndrender, or install it with cmake --install");
}

}  // namespace

std::vector<fs::path> image_io_module_candidates() {
  const fs::path here = own_folder();
  if (here.empty()) return {fs::path(kImageIoModuleName)};
  return {here / kImageIoModuleName,
          (here / ".." / "lib" / "ndrender" / kImageIoModuleName).lexically_normal()};
}

const ImageIo& image_io() {
  static std::mutex mutex;
  static std::unique_ptr<ImageIo> loaded;
  std::lock_guard lock(mutex);
  if (!loaded) loaded = std::make_unique<ImageIo>(load_module());
  return *loaded;
}

void rethrow(const ImageIoFailure& failure) {
  switch (failure.kind) {
    case ImageIoFailure::Kind::kNone:
      return;
    case ImageIoFailure::Kind::kInput:
      if (failure.where.file.empty() && failure.where.line == 0 && failure.where.json_path.empty())
        throw InputError(failure.message);
      throw InputError(failure.where, failure.message);
    case ImageIoFailure::Kind::kOutput:
      if (failure.path.empty()) throw OutputError(failure.message);
      throw OutputError(failure.path, failure.message);
    case ImageIoFailure::Kind::kOther:
      throw Error(failure.code, failure.what);
  }
}

namespace {
template <class F>
void call(F&& f) {
  ImageIoFailure failure;
  f(failure);
  rethrow(failure);
}
}  // namespace

void ImageIo::write_frame(const Framebuffer& framebuffer, const fs::path& target,
                          const FrameFileOptions& options) const {
  call([&](ImageIoFailure& e) { api_->write_frame(framebuffer, target, options, e); });
}

FloatImage ImageIo::read_image(const fs::path& path) const {
  FloatImage image;
  call([&](ImageIoFailure& e) { api_->read_image(path, false, image, e); });
  return image;
}

FloatImage ImageIo::read_header(const fs::path& path) const {
  FloatImage image;
  call([&](ImageIoFailure& e) { api_->read_image(path, true, image, e); });
  return image;
}

FrameReport ImageIo::check_frame(const fs::path& path, int width, int height,
                                 bool full_decode) const {
  FrameReport report;
  call([&](ImageIoFailure& e) { api_->check_frame(path, width, height, full_decode, report, e); });
  return report;
}

void ImageIo::write_gif_preview(const std::vector<fs::path>& frames, const fs::path& target,
                                double fps, int max_size) const {
  call([&](ImageIoFailure& e) { api_->write_gif_preview(frames, target, fps, max_size, e); });
}

}  // namespace ndr
