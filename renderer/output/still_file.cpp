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

bool is_still_output(const std::filesystem::path& output, std::size_t frames_selected) {
  return frames_selected == 1 && still_format_for(output).has_value();
}

}  // namespace ndr
