#include <ndrender/encode/gif_preview.h>
#include <ndrender/encode/image_io.h>
#include <ndrender/encode/video_format.h>

namespace ndr {

namespace fs = std::filesystem;

fs::path gif_preview_path(const fs::path& dir) { return dir / "preview.gif"; }

double write_gif_preview(const std::vector<fs::path>& frames, const fs::path& target, double fps,
                         int max_size) {
  const int step = gif_frame_step(fps);
  if (step == 1) {
    image_io().write_gif_preview(frames, target, fps, max_size);
    return fps;
  }
  std::vector<fs::path> kept;
  for (std::size_t i = 0; i < frames.size(); i += static_cast<std::size_t>(step)) {
    kept.push_back(frames[i]);
  }
  image_io().write_gif_preview(kept, target, fps / step, max_size);
  return fps / step;
}

}  // namespace ndr
