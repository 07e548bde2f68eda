#include <ndrender/compare/frame_comparison.h>
#include <ndrender/core/error.h>

#include <algorithm>
#include <cctype>
#include <system_error>

namespace ndr {

namespace fs = std::filesystem;

std::optional<int> frame_number_of(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext != ".png" && ext != ".exr") return std::nullopt;
  const std::string stem = file.stem().string();
  const std::string prefix = "frame_";
  if (stem.size() <= prefix.size() || stem.compare(0, prefix.size(), prefix) != 0)
    return std::nullopt;
  const std::string digits = stem.substr(prefix.size());
  if (digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); })) {
    return std::nullopt;
  }
  return std::stoi(digits);
}

std::vector<fs::path> list_frame_files(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(SourceLocation{dir.string(), 0, 0, {}}, "not a folder of frames");
  std::vector<std::pair<int, fs::path>> found;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    if (const auto n = frame_number_of(it->path())) found.emplace_back(*n, it->path());
  }
  if (ec)
    throw InputError(SourceLocation{dir.string(), 0, 0, {}},
                     "cannot list the folder: " + ec.message());
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& [n, p] : found) out.push_back(std::move(p));
  return out;
}

std::string FrameComparison::line() const {
  const std::string name = reference.filename().string();
  if (missing) return name + ": missing in " + actual.parent_path().string();
  std::string text = name + ": " + difference.summary();
  if (diff_image) text += "; diff " + diff_image->string();
  return text;
}

std::vector<FrameComparison> compare_frames(
    const std::vector<std::pair<fs::path, fs::path>>& reference_and_actual,
    const CompareTolerance& tolerance, const std::optional<fs::path>& diff_dir) {
  std::vector<FrameComparison> out;
  for (const auto& [reference, actual] : reference_and_actual) {
    FrameComparison c;
    c.reference = reference;
    c.actual = actual;
    std::error_code ec;
    if (!fs::is_regular_file(c.actual, ec)) {
      c.missing = true;
      out.push_back(std::move(c));
      continue;
    }
    const FloatImage actual_image = read_image(c.actual);
    const FloatImage reference_image = read_image(reference);
    c.difference = compare_images(actual_image, reference_image, tolerance);
    if (!c.difference.passed && diff_dir) {
      fs::create_directories(*diff_dir, ec);
      c.diff_image = *diff_dir / (reference.stem().string() + ".diff.png");
      write_difference_image(actual_image, reference_image, *c.diff_image);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<FrameComparison> compare_frame_folders(const fs::path& reference_dir,
                                                   const fs::path& actual_dir,
                                                   const CompareTolerance& tolerance,
                                                   const std::optional<fs::path>& diff_dir) {
  std::vector<std::pair<fs::path, fs::path>> pairs;
  for (const fs::path& reference : list_frame_files(reference_dir)) {
    pairs.emplace_back(reference, actual_dir / reference.filename());
  }
  return compare_frames(pairs, tolerance, diff_dir);
}

}  // namespace ndr
