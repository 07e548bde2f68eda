#include <OpenImageIO/filesystem.h>
#include <ndrender/core/error.h>
#include <ndrender/imageio/atomic_image_output.h>
#include <ndrender/imageio/oiio_message.h>

#include <algorithm>
#include <cstring>
#include <mutex>

namespace ndr {

namespace fs = std::filesystem;

// An IOProxy on an open descriptor: positioned writes, the first failure kept.
class DescriptorOutput final : public OIIO::Filesystem::IOProxy {
 public:
  explicit DescriptorOutput(int fd) : IOProxy("", Write), fd_(fd) {}
  const char* proxytype() const override { return "ndrender-descriptor"; }
  std::size_t write(const void* buf, std::size_t size) override {
    const std::size_t n = pwrite(buf, size, m_pos);
    m_pos += static_cast<int64_t>(n);
    return n;
  }
  std::size_t pwrite(const void* buf, std::size_t size, int64_t offset) override {
    const int failure = write_all_at(fd_, buf, size, offset);
    std::lock_guard lock(mutex_);
    if (failure != 0) {
      if (errno_ == 0) errno_ = failure;
      return 0;
    }
    end_ = std::max(end_, static_cast<std::size_t>(offset) + size);
    return size;
  }
  std::size_t size() const override { return end_; }
  // The errno of the first failed write, or 0.
  int failure() const {
    std::lock_guard lock(mutex_);
    return errno_;
  }

 private:
  int fd_;
  std::size_t end_ = 0;
  int errno_ = 0;
  mutable std::mutex mutex_;
};

AtomicImageOutput::AtomicImageOutput(fs::path target)
    : file_(std::move(target)), proxy_(std::make_unique<DescriptorOutput>(file_.fd())) {
  out_ = OIIO::ImageOutput::create(file_.temp_path().string());
  if (!out_) {
    throw OutputError(file_.target().string(), "OpenImageIO has no writer for this file type: " +
                                                   oiio_message(OIIO::geterror()));
  }
  // OIIO 2.4's TIFF writer through an IOProxy writes a TIFF without its ImageLength field: it is
  // given the descriptor's /proc path instead, like a plugin without proxy support.
  const bool proxy_ok = std::string(out_->format_name()) != "tiff";
  if (proxy_ok && out_->supports("ioproxy") && out_->set_ioproxy(proxy_.get())) {
    open_name_ = file_.temp_path().string();  // for the plugin's messages; the proxy is used
  } else {
    open_name_ = "/proc/self/fd/" + std::to_string(file_.fd());
  }
}

// Members go in reverse order: the plugin (which may still write to the proxy as it closes),
// then the proxy, then the temporary file.
AtomicImageOutput::~AtomicImageOutput() = default;

void AtomicImageOutput::open(const OIIO::ImageSpec& spec) {
  if (!out_->open(open_name_, spec)) fail("cannot open for writing");
}

void AtomicImageOutput::fail(const std::string& what, const std::string& detail) {
  std::string why;
  if (const int failure = proxy_->failure(); failure != 0) {
    why = std::strerror(failure);
  } else if (!detail.empty()) {
    why = oiio_message(detail);
  } else {
    why = oiio_message(out_->geterror());
  }
  throw OutputError(file_.target().string(), what + ": " + why);
}

void AtomicImageOutput::commit() {
  const bool closed = out_->close();
  if (proxy_->failure() != 0) fail("write failed");
  if (!closed) fail("cannot finish the file");
  out_.reset();
  file_.commit();
}

void write_image_atomically(const OIIO::ImageBuf& image, const fs::path& target,
                            OIIO::TypeDesc format) {
  AtomicImageOutput out(target);
  OIIO::ImageSpec spec = image.spec();
  spec.set_format(format);
  out.open(spec);
  if (!image.write(&out.output())) out.fail("cannot write the image", image.geterror());
  out.commit();
}

}  // namespace ndr
