#include <ndrender/core/error.h>
#include <ndrender/encode/image_io.h>
#include <ndrender/encode/png_structure.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/vector/vector_frame_writer.h>

#include <algorithm>
#include <cstdint>
#include <system_error>
#include <vector>

namespace ndr {

namespace fs = std::filesystem;

fs::path frame_path(const fs::path& dir, int frame, int frame_count, const std::string& extension) {
  NDR_DCHECK(frame >= 0);
  int digits = 1;
  for (int largest = frame_count > 1 ? frame_count - 1 : 0; largest >= 10; largest /= 10) ++digits;
  if (digits < 4) digits = 4;
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < digits) {
    number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  }
  std::string ext = extension;
  if (!ext.empty() && ext.front() != '.') ext.insert(0, 1, '.');
  return dir / ("frame_" + number + ext);
}

fs::path default_output_folder(const std::string& scene_name) {
  const bool one_component = !scene_name.empty() && scene_name != "." && scene_name != ".." &&
                             scene_name.find('/') == std::string::npos &&
                             scene_name.find('\0') == std::string::npos;
  if (!one_component) {
    throw InputError("scene name '" + printable(scene_name) +
                     "' cannot name the default output folder out/<scene name>; expected one "
                     "folder name, or pass -o DIR");
  }
  return fs::path("out") / scene_name;
}

fs::path output_folder_or_default(const std::string& given, const std::string& scene_name,
                                  const fs::path& subfolder) {
  if (!given.empty()) return given;
  return subfolder.empty() ? default_output_folder(scene_name)
                           : default_output_folder(scene_name) / subfolder;
}

FrameReport check_frame(const fs::path& path, int width, int height, FrameCheck check) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return {FrameStatus::kMissing, ""};
  if (!fs::is_regular_file(status)) return {FrameStatus::kUnreadable, "not a regular file"};
  // SVG and PDF frames (vector_frame_writer.h): complete when they end with their trailer (their
  // size is the document's, which the writer set; it is not read back).
  if (path.extension() == ".svg" || path.extension() == ".pdf") {
    const VectorFormat format =
        path.extension() == ".svg" ? VectorFormat::kSvg : VectorFormat::kPdf;
    if (vector_frame_is_complete(path, format)) return {FrameStatus::kComplete, ""};
    return {FrameStatus::kUndecodable, "the document does not end with its format's trailer"};
  }
  const bool full = check == FrameCheck::kFullDecode;
  // A PNG is checked whole by the project's own code before libpng sees it (png_structure.h says
  // why): every chunk and CRC, and image data that inflates to exactly its rows. For a PNG that
  // is the full decode; other formats are decoded by OpenImageIO below.
  if (full) {
    if (const auto problem = png_structure_problem(path)) {
      return {FrameStatus::kUndecodable, *problem};
    }
  }
  // A PNG's size is in its IHDR: read here, so that checking PNG frames never loads the image
  // I/O module (encode/image_io.h). Other formats: OpenImageIO, in the module.
  const PngHeaderResult png = read_png_header(path);
  if (png.status == PngHeaderStatus::kBad) return {FrameStatus::kUnreadable, png.problem};
  if (png.status == PngHeaderStatus::kNotPng)
    return image_io().check_frame(path, width, height, full);
  if (png.header.width != width || png.header.height != height) {
    return {FrameStatus::kWrongSize, std::to_string(png.header.width) + "×" +
                                         std::to_string(png.header.height) + " pixels, expected " +
                                         std::to_string(width) + "×" + std::to_string(height)};
  }
  return {FrameStatus::kComplete, ""};
}

bool frame_is_complete(const fs::path& path, int width, int height) {
  return check_frame(path, width, height, FrameCheck::kFullDecode).complete();
}

}  // namespace ndr
