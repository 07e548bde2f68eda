#include <ndrender/encode/gif_preview.h>
#include <ndrender/encode/image_io.h>

namespace ndr {

namespace fs = std::filesystem;

fs::path gif_preview_path(const fs::path& dir) { return dir / "preview.gif"; }

void write_gif_preview(const std::vector<fs::path>& frames, const fs::path& target, double fps,
                       int max_size) {
  image_io().write_gif_preview(frames, target, fps, max_size);
}

}  // namespace ndr
