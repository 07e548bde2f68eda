#include <ndrender/core/ascii_lower.h>
#include <ndrender/core/join_names.h>
#include <ndrender/output/still_file.h>

#include <algorithm>
#include <cctype>

namespace ndr {

const std::vector<StillFormat>& still_formats() {
  static const std::vector<StillFormat> formats{
      {".png", ImageFormat::kPng},   {".exr", ImageFormat::kExr}, {".tif", ImageFormat::kTiff},
      {".tiff", ImageFormat::kTiff}, {".svg", ImageFormat::kSvg}, {".pdf", ImageFormat::kPdf}};
  return formats;
}

std::optional<ImageFormat> still_format_for(const std::filesystem::path& name) {
  std::string ext = name.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const StillFormat& f : still_formats()) {
    if (f.extension == ext) return f.format;
  }
  return std::nullopt;
}

std::optional<std::string> unsupported_still_problem(const std::filesystem::path& output) {
  static const char* const kOtherImageExtensions[] = {
      ".jpg",  ".jpeg", ".jpe", ".jfif", ".webp", ".bmp", ".dib", ".gif", ".avif", ".heic",
      ".heif", ".jxl",  ".jp2", ".j2k",  ".tga",  ".ppm", ".pgm", ".pbm", ".pnm",  ".pam",
      ".ico",  ".psd",  ".eps", ".ps",   ".hdr",  ".dds", ".dpx", ".cin", ".sgi",  ".rgb",
      ".xpm",  ".xbm",  ".pcx", ".qoi",  ".apng", ".jng", ".mng", ".wmf", ".emf"};
  const std::string ext = ascii_lower(output.extension().string());
  if (std::find(std::begin(kOtherImageExtensions), std::end(kOtherImageExtensions), ext) ==
      std::end(kOtherImageExtensions)) {
    return std::nullopt;
  }
  std::vector<std::string> names;
  for (const StillFormat& f : still_formats()) names.push_back(f.extension);
  const std::string last = names.back();
  names.pop_back();
  std::string problem = ext + " is not a format ndrender writes; expected a still named " +
                        join_names(names) + " or " + last + ", or -o DIR for a folder of frames";
  if (ext == ".gif") problem += " (a GIF animation is --video NAME.gif)";
  return problem;
}

bool is_still_output(const std::filesystem::path& output, std::size_t frames_selected) {
  return frames_selected == 1 && still_format_for(output).has_value();
}

}  // namespace ndr
