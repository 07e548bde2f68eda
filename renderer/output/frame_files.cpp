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

ExpectedFrame expected_frame(const Scene& scene, int bits) {
  return {scene.image.width, scene.image.height, bits, scene.image.background_alpha < 1.0f ? 4 : 3};
}

namespace {

// Why a PNG's header is not that of the frame expected, or "".
std::string png_header_problem(const PngHeader& png, const ExpectedFrame& e) {
  const int width = e.width, height = e.height;
  if (png.width != width || png.height != height) {
    return std::to_string(png.width) + "×" + std::to_string(png.height) + " pixels, expected " +
           std::to_string(width) + "×" + std::to_string(height);
  }
  const bool rgb = png.colour_type == 2 || png.colour_type == 6;
  const bool channels_ok = e.channels == 0 ? rgb : png.channels == e.channels && rgb;
  const bool bits_ok = e.bits == 0 ? png.bits == 8 || png.bits == 16 : png.bits == e.bits;
  if (channels_ok && bits_ok) return "";
  const std::string wanted =
      (e.channels == 4   ? std::string("RGBA")
       : e.channels == 3 ? "RGB"
                         : "RGB or RGBA") +
      " at " + (e.bits == 0 ? std::string("8 or 16") : std::to_string(e.bits)) + " bits";
  const std::string kind = png_colour_type_name(png.colour_type);
  return (kind[0] == 'R' ? "an " : "a ") + kind + " PNG at " + std::to_string(png.bits) +
         " bits, expected " + wanted;
}

}  // namespace

FrameReport check_frame(const fs::path& path, const ExpectedFrame& expected, FrameCheck check) {
  const int width = expected.width, height = expected.height;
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
  if (std::string problem = png_header_problem(png.header, expected); !problem.empty()) {
    const bool size = png.header.width != width || png.header.height != height;
    return {size ? FrameStatus::kWrongSize : FrameStatus::kWrongType, std::move(problem)};
  }
  return {FrameStatus::kComplete, ""};
}

bool frame_is_complete(const fs::path& path, const ExpectedFrame& expected) {
  return check_frame(path, expected, FrameCheck::kFullDecode).complete();
}

}  // namespace ndr
