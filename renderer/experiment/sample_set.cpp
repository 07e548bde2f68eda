#include <ndrender/core/ascii_lower.h>
#include <ndrender/core/error.h>
#include <ndrender/core/input_file.h>
#include <ndrender/encode/image_io.h>
#include <ndrender/experiment/sample_set.h>
#include <ndrender/geometry/token_lines.h>
#include <ndrender/scene/scene_limits.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <string_view>
#include <vector>

namespace ndr {

namespace fs = std::filesystem;

namespace {

// Extensions read as images; other files in the folder (a README, a .pov) are ignored.
const std::set<std::string> kImageExtensions = {".png", ".jpg", ".jpeg", ".pgm", ".pnm",
                                                ".ppm", ".tif", ".tiff", ".bmp", ".exr",
                                                ".hdr", ".tga", ".gif",  ".webp"};

SourceLocation at(const fs::path& file, int line = 0, int column = 0) {
  SourceLocation where;
  where.file = file.string();
  where.line = line;
  where.column = column;
  return where;
}

std::string values_limit_text() {
  return format_count(static_cast<double>(kMaxSampleValues)) + " values (" +
         format_bytes(8.0 * kMaxSampleValues) + " of doubles)";
}

std::string_view trimmed(std::string_view s) {
  const std::size_t lead = s.find_first_not_of(" \t");
  if (lead == std::string_view::npos) return {};
  return s.substr(lead, s.find_last_not_of(" \t") - lead + 1);
}

// One CSV line's values, appended to `values`; throws at the field that is not a finite number.
void parse_csv_line(std::string_view line, int number, const fs::path& file,
                    std::vector<double>& values) {
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = std::min(line.find(',', pos), line.size());
    const std::string_view raw = line.substr(pos, comma - pos);
    const std::string_view field = trimmed(raw);
    const std::size_t lead =
        field.empty() ? 0 : static_cast<std::size_t>(field.data() - raw.data());
    const SourceLocation where = at(file, number, text_position(line, pos + lead).column);
    const auto v = parse_finite_double(field);
    if (!v && reads_as_number(field))
      throw InputError(where, "'" + printable(field) + "' is not a finite number");
    if (!v)
      throw InputError(
          where, "'" + printable(field) + "' is not a number; expected comma-separated numbers");
    if (values.size() == kMaxSampleValues)
      throw InputError(where, "the samples up to here hold more than " + values_limit_text() +
                                  "; expected at most that");
    values.push_back(*v);
    if (comma == line.size()) return;
    pos = comma + 1;
  }
}

// A folder entry with an image extension must be a regular file of at most kMaxImageFileBytes:
// checked before OpenImageIO opens it (a FIFO would block it, a huge file is never an image).
void check_image_file(const fs::directory_entry& entry) {
  std::error_code ec;
  if (!entry.is_regular_file(ec))
    throw InputError(at(entry.path()),
                     std::string(entry.is_directory(ec) ? "is a folder" : "is not a regular file") +
                         "; expected an image file");
  const std::uintmax_t bytes = entry.file_size(ec);
  if (ec) throw InputError(at(entry.path()), "cannot read the image (" + ec.message() + ")");
  if (bytes > kMaxImageFileBytes)
    throw InputError(at(entry.path()), "is " + format_count(static_cast<double>(bytes)) +
                                           " bytes; expected at most " +
                                           format_count(static_cast<double>(kMaxImageFileBytes)) +
                                           " (" +
                                           format_bytes(static_cast<double>(kMaxImageFileBytes)) +
                                           "), the limit for an image file");
}

std::vector<fs::path> image_files(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.' ||
        !kImageExtensions.count(ascii_lower(entry.path().extension().string())))
      continue;
    check_image_file(entry);
    files.push_back(entry.path());
  }
  if (ec) throw InputError(at(folder), "cannot list the folder (" + ec.message() + ")");
  if (files.empty())
    throw InputError(at(folder), "has no image files; expected greyscale images (.png, .pgm, ...)");
  std::sort(files.begin(), files.end());
  return files;
}

// The header of the first image fixes the size of the samples: checked against the limit before
// any pixel is read.
void size_samples(SampleSet& set, const FloatImage& spec, const fs::path& file, std::size_t count) {
  const double values = static_cast<double>(count) * spec.width * spec.height;
  if (values > static_cast<double>(kMaxSampleValues))
    throw InputError(at(file), "is " + std::to_string(spec.width) + "x" +
                                   std::to_string(spec.height) + ": the " + std::to_string(count) +
                                   " images of the folder hold " + format_count(values) +
                                   " values; expected at most " + values_limit_text() +
                                   " (scale the images down, or use fewer)");
  set.image_width = spec.width;
  set.image_height = spec.height;
  set.samples.resize(static_cast<Eigen::Index>(count),
                     static_cast<Eigen::Index>(spec.width) * spec.height);
}

// The header, through the image I/O module (encode/image_io.h), checked before any pixel is read.
FloatImage open_image_header(const fs::path& file) {
  FloatImage spec;
  try {
    spec = image_io().read_header(file);
  } catch (const InputError& e) {
    throw InputError(at(file), e.message());
  }
  if (spec.width < 1 || spec.height < 1 || spec.depth != 1 || spec.channels < 1)
    throw InputError(at(file), "is " + std::to_string(spec.width) + "x" +
                                   std::to_string(spec.height) + "x" + std::to_string(spec.depth) +
                                   " with " + std::to_string(spec.channels) +
                                   " channels; expected a 2-D image");
  const double values = static_cast<double>(spec.width) * spec.height * spec.channels;
  if (values > static_cast<double>(kMaxSampleValues))
    throw InputError(at(file),
                     "is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         " with " + std::to_string(spec.channels) +
                         " channels: " + format_count(values) + " values; expected at most " +
                         values_limit_text() + " (scale the image down)");
  return spec;
}

// Row k of the samples: the image as greyscale (channel 0, or Rec. 709 luma for colour).
void read_image_row(const fs::path& file, const fs::path& first, std::size_t count, SampleSet& set,
                    Eigen::Index k) {
  const FloatImage spec = open_image_header(file);
  if (k == 0) size_samples(set, spec, file, count);
  if (spec.width != set.image_width || spec.height != set.image_height)
    throw InputError(at(file),
                     "is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         "; expected " + std::to_string(set.image_width) + "x" +
                         std::to_string(set.image_height) + " like " +
                         printable(first.filename().string()) + " (scale the images to one size)");
  FloatImage image;
  try {
    image = image_io().read_image(file);
  } catch (const InputError& e) {
    throw InputError(at(file), e.message());
  }
  if (image.width != spec.width || image.height != spec.height || image.channels != spec.channels)
    throw InputError(at(file), "changed while it was read; expected the same image");
  const int c = image.channels;
  const std::vector<float>& pixels = image.pixels;
  for (Eigen::Index i = 0; i < set.samples.cols(); ++i) {
    const float* p = &pixels[static_cast<std::size_t>(i) * c];
    set.samples(k, i) = c >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
  }
}

}  // namespace

SampleSet read_sample_set(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return read_image_samples(path);
  if (!fs::exists(path, ec))
    throw InputError(at(path), "no such file or folder; expected a folder of images or a CSV file");
  return read_csv_samples(path);
}

SampleSet parse_csv_samples(std::string_view text, const fs::path& file) {
  std::vector<double> values;
  std::size_t width = 0;
  int first_line = 0;
  int number = 1;
  for (std::size_t start = 0; start < text.size(); ++number) {
    const std::size_t newline = std::min(text.find('\n', start), text.size());
    std::string_view line = text.substr(start, newline - start);
    start = newline + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view content = trimmed(line);
    if (content.empty() || content[0] == '#') continue;
    const std::size_t before = values.size();
    parse_csv_line(line, number, file, values);
    const std::size_t row = values.size() - before;
    if (first_line == 0) {
      first_line = number;
      width = row;
    } else if (row != width) {
      throw InputError(at(file, number), "has " + std::to_string(row) + " values; expected " +
                                             std::to_string(width) + " like line " +
                                             std::to_string(first_line));
    }
  }
  if (values.empty())
    throw InputError(at(file), "has no samples; expected one sample a line, comma-separated");
  SampleSet set;
  set.source = file.string();
  const auto rows = static_cast<Eigen::Index>(values.size() / width);
  set.samples =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          values.data(), rows, static_cast<Eigen::Index>(width));
  return set;
}

SampleSet read_csv_samples(const fs::path& file) {
  return parse_csv_samples(read_input_file(file, "CSV file", {}, kMaxSampleFileBytes), file);
}

SampleSet read_image_samples(const fs::path& folder) {
  const std::vector<fs::path> files = image_files(folder);
  SampleSet set;
  set.source = folder.string();
  for (std::size_t k = 0; k < files.size(); ++k)
    read_image_row(files[k], files.front(), files.size(), set, static_cast<Eigen::Index>(k));
  return set;
}

}  // namespace ndr
