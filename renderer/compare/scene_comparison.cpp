#include <ndrender/compare/scene_comparison.h>
#include <ndrender/core/error.h>
#include <ndrender/encode/png_structure.h>
#include <ndrender/render/render_animation.h>

#include <string>

namespace ndr {

namespace fs = std::filesystem;

std::pair<ImageFormat, int> reference_format(const std::vector<fs::path>& references) {
  if (references.empty())
    throw InputError("no reference frames (files named frame_<number>.png or .exr)");
  std::optional<std::pair<ImageFormat, int>> found;
  for (const fs::path& ref : references) {
    const ImageFormat format = ref.extension() == ".exr" ? ImageFormat::kExr : ImageFormat::kPng;
    int bits = 8;
    if (format == ImageFormat::kPng) {
      const PngHeaderResult png = read_png_header(ref);
      if (png.status != PngHeaderStatus::kPng)
        throw InputError(SourceLocation{ref.string(), 0, 0, {}},
                         "cannot read the reference frame: " +
                             (png.status == PngHeaderStatus::kBad ? png.problem
                                                                  : std::string("not a PNG file")));
      bits = png.header.bits == 16 ? 16 : 8;
    }
    if (found && (found->first != format || found->second != bits)) {
      throw InputError(SourceLocation{ref.string(), 0, 0, {}},
                       "the reference frames mix formats or bit depths; keep one kind per folder");
    }
    found = std::pair{format, bits};
  }
  return *found;
}

std::vector<FrameComparison> compare_scene_with_references(
    const Scene& scene, const fs::path& reference_dir, const fs::path& render_dir,
    const CompareTolerance& tolerance, const std::optional<fs::path>& diff_dir, int threads) {
  const std::vector<fs::path> references = list_frame_files(reference_dir);
  if (references.empty()) {
    throw InputError(SourceLocation{reference_dir.string(), 0, 0, {}},
                     "no reference frames (files named frame_<number>.png or .exr)");
  }
  RenderOptions options;
  options.output_dir = render_dir;
  std::tie(options.format, options.bits) = reference_format(references);
  options.threads = threads;
  std::vector<std::pair<fs::path, fs::path>> pairs;
  for (const fs::path& ref : references) {
    const int frame = *frame_number_of(ref);
    if (frame >= scene.animation.frame_count) {
      throw InputError(SourceLocation{ref.string(), 0, 0, {}},
                       "frame " + std::to_string(frame) + " is beyond the scene's " +
                           std::to_string(scene.animation.frame_count) + " frames (0 … " +
                           std::to_string(scene.animation.frame_count - 1) + ")");
    }
    options.frames.push_back(frame);
    // Matched by frame number, not by name: the references may number their files differently.
    pairs.emplace_back(ref, frame_file(scene, options, frame));
  }
  render_animation(scene, options);
  return compare_frames(pairs, tolerance, diff_dir);
}

}  // namespace ndr
