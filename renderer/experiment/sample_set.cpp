#include "experiment/sample_set.h"

#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <vector>

#include "core/error.h"

namespace ndr {

namespace fs = std::filesystem;

namespace {

// Extensions read as images; other files in the folder (a README, a .pov) are ignored.
const std::set<std::string> kImageExtensions = {".png", ".jpg", ".jpeg", ".pgm", ".pnm",
                                                ".ppm", ".tif", ".tiff", ".bmp", ".exr",
                                                ".hdr", ".tga", ".gif",  ".webp"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

SourceLocation at(const fs::path& file, int line = 0, int column = 0) {
  SourceLocation where;
  where.file = file.string();
  where.line = line;
  where.column = column;
  return where;
}

}  // namespace

SampleSet read_sample_set(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return read_image_samples(path);
  if (!fs::exists(path, ec))
    throw InputError(at(path), "no such file or folder; expected a folder of images or a CSV file");
  return read_csv_samples(path);
}

SampleSet read_csv_samples(const fs::path& file) {
  std::ifstream in(file);
  if (!in)
    throw InputError(at(file), std::string("cannot open the file (") + std::strerror(errno) + ")");
  std::vector<std::vector<double>> rows;
  int first_line = 0;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    std::vector<double> row;
    size_t pos = 0;
    while (true) {
      const size_t comma = line.find(',', pos);
      const size_t end = comma == std::string::npos ? line.size() : comma;
      std::string field = line.substr(pos, end - pos);
      const size_t lead = field.find_first_not_of(" \t");
      const int column = static_cast<int>(pos + (lead == std::string::npos ? 0 : lead)) + 1;
      const size_t last = field.find_last_not_of(" \t");
      field = lead == std::string::npos ? "" : field.substr(lead, last - lead + 1);
      char* stop = nullptr;
      const double v = field.empty() ? 0.0 : std::strtod(field.c_str(), &stop);
      if (field.empty() || *stop != '\0') {
        throw InputError(at(file, number, column),
                         "'" + field + "' is not a number; expected comma-separated numbers");
      }
      if (!std::isfinite(v))
        throw InputError(at(file, number, column), "'" + field + "' is not a finite number");
      row.push_back(v);
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    if (!rows.empty() && row.size() != rows.front().size()) {
      throw InputError(at(file, number), "has " + std::to_string(row.size()) +
                                             " values; expected " +
                                             std::to_string(rows.front().size()) + " like line " +
                                             std::to_string(first_line));
    }
    if (rows.empty()) first_line = number;
    rows.push_back(std::move(row));
  }
  if (rows.empty())
    throw InputError(at(file), "has no samples; expected one sample a line, comma-separated");
  SampleSet set;
  set.source = file.string();
  set.samples.resize(static_cast<Eigen::Index>(rows.size()),
                     static_cast<Eigen::Index>(rows.front().size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t j = 0; j < rows[i].size(); ++j) set.samples(i, j) = rows[i][j];
  }
  return set;
}

SampleSet read_image_samples(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && !name.empty() && name[0] != '.' &&
        kImageExtensions.count(lower(entry.path().extension().string()))) {
      files.push_back(entry.path());
    }
  }
  if (ec) throw InputError(at(folder), "cannot list the folder (" + ec.message() + ")");
  if (files.empty())
    throw InputError(at(folder), "has no image files; expected greyscale images (.png, .pgm, ...)");
  std::sort(files.begin(), files.end());
  SampleSet set;
  set.source = folder.string();
  for (size_t k = 0; k < files.size(); ++k) {
    OIIO::ImageBuf image(files[k].string());
    if (!image.read(0, 0, /*force=*/true, OIIO::TypeDesc::FLOAT)) {
      throw InputError(at(files[k]), "cannot read the image (" + image.geterror() + ")");
    }
    const OIIO::ImageSpec& spec = image.spec();
    if (k == 0) {
      set.image_width = spec.width;
      set.image_height = spec.height;
      set.samples.resize(static_cast<Eigen::Index>(files.size()),
                         static_cast<Eigen::Index>(spec.width) * spec.height);
    } else if (spec.width != set.image_width || spec.height != set.image_height) {
      throw InputError(at(files[k]),
                       "is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                           "; expected " + std::to_string(set.image_width) + "x" +
                           std::to_string(set.image_height) + " like " +
                           files.front().filename().string() + " (scale the images to one size)");
    }
    std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
    image.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels.data());
    const int c = spec.nchannels;
    for (int i = 0; i < spec.width * spec.height; ++i) {
      const float* p = &pixels[static_cast<size_t>(i) * c];
      // Greyscale (+ alpha) uses channel 0; colour becomes Rec. 709 luma.
      const double grey = c >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
      set.samples(static_cast<Eigen::Index>(k), i) = grey;
    }
  }
  return set;
}

}  // namespace ndr
