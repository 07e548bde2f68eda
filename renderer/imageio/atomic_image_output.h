#pragma once
// AtomicImageOutput: an OpenImageIO ImageOutput that writes into an AtomicFile
// (core/atomic_file.h), for every image ndrender writes through OpenImageIO (frames and the GIF
// preview).
//
// Why through the descriptor, and why our own check of every write:
//  - OpenImageIO's writers open their file by name. AtomicFile created the temporary with O_EXCL
//    under an unpredictable name, but in a folder that others can write, the name could be
//    swapped for a symlink between that creation and OIIO's open. So the bytes go through an
//    IOProxy on AtomicFile's descriptor (`supports("ioproxy")`: OIIO 2.4's PNG, OpenEXR and GIF
//    writers do), which no rename in the folder can redirect. A plugin without IOProxy support
//    is given /proc/self/fd/<fd>: Linux resolves that to the same open file, not through the
//    folder (such a plugin's write errors are then only what it reports itself).
//  - The proxy records the first failed write (ENOSPC, EIO) itself, and commit() fails on it even
//    when the plugin does not report it: OIIO 2.4's PNG writer ignores short writes, so a full disk
//    used to give exit 0 with empty frames under their final names.

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <ndrender/core/atomic_file.h>

#include <filesystem>
#include <memory>
#include <string>

namespace ndr {

class DescriptorOutput;

class AtomicImageOutput {
 public:
  // Creates the temporary file and an ImageOutput for target's extension. Throws OutputError.
  explicit AtomicImageOutput(std::filesystem::path target);
  ~AtomicImageOutput();
  AtomicImageOutput(const AtomicImageOutput&) = delete;
  AtomicImageOutput& operator=(const AtomicImageOutput&) = delete;

  OIIO::ImageOutput& output() { return *out_; }
  // The file name to pass to output().open(…).
  const std::string& open_name() const { return open_name_; }

  // Opens the output with `spec`. Throws OutputError.
  void open(const OIIO::ImageSpec& spec);

  // Throws OutputError naming the target: "<what>: <why>", why being the failed write's errno
  // text if one failed, else `detail`, else the ImageOutput's message.
  [[noreturn]] void fail(const std::string& what, const std::string& detail = "");

  // Closes the image (its result checked), checks that every byte reached the file, and renames
  // it into place. Throws OutputError; the target is then untouched and the temporary removed.
  void commit();

 private:
  AtomicFile file_;
  std::unique_ptr<DescriptorOutput> proxy_;
  std::unique_ptr<OIIO::ImageOutput> out_;
  std::string open_name_;
};

// Writes `image` to `target` atomically, converting its pixels to `format` (e.g. UINT8).
// Throws OutputError naming `target`.
void write_image_atomically(const OIIO::ImageBuf& image, const std::filesystem::path& target,
                            OIIO::TypeDesc format);

}  // namespace ndr
