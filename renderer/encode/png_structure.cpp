#include <ndrender/encode/png_signature.h>
#include <ndrender/encode/png_structure.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <memory>
#include <vector>

namespace ndr {

namespace {

constexpr std::uint32_t kMaxChunkLength = 0x7FFFFFFF;  // PNG spec: lengths fit in 31 bits
// libpng's default user limits (PNG_USER_WIDTH_MAX, PNG_USER_HEIGHT_MAX): beyond them it refuses
// the file with its own message, so they are refused here first.
constexpr std::uint32_t kMaxSide = 1000000;
constexpr std::size_t kBuffer = 64 * 1024;

std::uint32_t big_endian(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

bool is_letter(unsigned char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

// A chunk type as text: four ASCII letters in a valid PNG, anything else shown as '?'.
std::string chunk_name(const unsigned char* type) {
  std::string name(4, '?');
  for (int i = 0; i < 4; ++i) {
    if (is_letter(type[i])) name[i] = static_cast<char>(type[i]);
  }
  return name;
}

struct Header {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, colour_type = 0, interlace = 0;
};

int channels_of(int colour_type) {
  switch (colour_type) {
    case 0:
      return 1;  // grey
    case 2:
      return 3;  // RGB
    case 3:
      return 1;  // palette index
    case 4:
      return 2;  // grey + alpha
    case 6:
      return 4;  // RGBA
    default:
      return 0;
  }
}

bool bit_depth_allowed(int colour_type, int bits) {
  switch (colour_type) {
    case 0:
      return bits == 1 || bits == 2 || bits == 4 || bits == 8 || bits == 16;
    case 3:
      return bits == 1 || bits == 2 || bits == 4 || bits == 8;
    case 2:
    case 4:
    case 6:
      return bits == 8 || bits == 16;
    default:
      return false;
  }
}

// The 13 bytes of IHDR.
std::optional<std::string> read_header(const unsigned char* d, Header& h) {
  h.width = big_endian(d);
  h.height = big_endian(d + 4);
  h.bit_depth = d[8];
  h.colour_type = d[9];
  h.interlace = d[12];
  if (h.width == 0 || h.height == 0 || h.width > kMaxSide || h.height > kMaxSide) {
    return "its IHDR says " + std::to_string(h.width) + "×" + std::to_string(h.height) +
           " pixels; expected sides from 1 to " + std::to_string(kMaxSide);
  }
  if (!bit_depth_allowed(h.colour_type, h.bit_depth)) {
    return "its IHDR has colour type " + std::to_string(h.colour_type) + " with bit depth " +
           std::to_string(h.bit_depth) + ", which PNG does not allow";
  }
  if (d[10] != 0 || d[11] != 0 || h.interlace > 1) {
    return "its IHDR names an unknown compression, filter or interlace method";
  }
  return std::nullopt;
}

// The rows the image data inflates to: one pass for a plain file, the seven Adam7 passes of an
// interlaced one (PNG spec §8.2), each as a row count and the bytes of one row with its filter
// byte. An empty pass (no columns or no rows) has no rows at all.
struct Pass {
  std::uint64_t rows = 0, row_bytes = 0;
};

std::vector<Pass> passes_of(const Header& h) {
  const std::uint64_t bits_per_pixel =
      static_cast<std::uint64_t>(channels_of(h.colour_type)) * static_cast<unsigned>(h.bit_depth);
  const auto row_bytes = [&](std::uint64_t columns) {
    return 1 + (columns * bits_per_pixel + 7) / 8;
  };
  if (h.interlace == 0) return {{h.height, row_bytes(h.width)}};
  // x0, y0, dx, dy of each Adam7 pass.
  constexpr int kAdam7[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::vector<Pass> passes;
  for (const auto& p : kAdam7) {
    const auto count = [](std::uint64_t size, int start, int step) -> std::uint64_t {
      return size > static_cast<std::uint64_t>(start) ? (size - start + step - 1) / step : 0;
    };
    const std::uint64_t columns = count(h.width, p[0], p[2]);
    const std::uint64_t rows = count(h.height, p[1], p[3]);
    if (columns > 0 && rows > 0) passes.push_back({rows, row_bytes(columns)});
  }
  return passes;
}

// Follows the inflated bytes through the passes' rows and checks the filter type that starts
// each row.
class RowChecker {
 public:
  explicit RowChecker(std::vector<Pass> passes) : passes_(std::move(passes)) {}

  std::optional<std::string> consume(const unsigned char* data, std::size_t size) {
    while (size > 0) {
      if (pass_ == passes_.size()) {
        return std::string("the image data is longer than its IHDR declares");
      }
      const Pass& p = passes_[pass_];
      if (offset_in_row_ == 0 && data[0] > 4) {
        return "the image data is corrupt: row " + std::to_string(rows_seen_) +
               " has filter type " + std::to_string(data[0]) + " (expected 0 to 4)";
      }
      const std::uint64_t step = std::min<std::uint64_t>(size, p.row_bytes - offset_in_row_);
      data += step;
      size -= static_cast<std::size_t>(step);
      offset_in_row_ += step;
      if (offset_in_row_ == p.row_bytes) {
        offset_in_row_ = 0;
        ++rows_seen_;
        if (++row_ == p.rows) {
          row_ = 0;
          ++pass_;
        }
      }
    }
    return std::nullopt;
  }

  bool complete() const { return pass_ == passes_.size(); }

 private:
  std::vector<Pass> passes_;
  std::size_t pass_ = 0;
  std::uint64_t row_ = 0, offset_in_row_ = 0, rows_seen_ = 0;
};

// The zlib stream spread over the IDAT chunks, inflated piece by piece into a fixed buffer.
class ImageData {
 public:
  explicit ImageData(std::vector<Pass> passes) : rows_(std::move(passes)), out_(kBuffer) {
    ok_ = inflateInit(&stream_) == Z_OK;
  }
  ~ImageData() {
    if (ok_) inflateEnd(&stream_);
  }
  ImageData(const ImageData&) = delete;
  ImageData& operator=(const ImageData&) = delete;

  std::optional<std::string> feed(const unsigned char* data, std::size_t size) {
    if (!ok_) return std::string("zlib could not start");
    if (ended_ && size > 0) return std::string("the image data goes on after its zlib stream ends");
    stream_.next_in = const_cast<Bytef*>(data);
    stream_.avail_in = static_cast<uInt>(size);
    // Until the input is used up and zlib holds no pending output (a full output buffer may
    // leave some), or the stream ends.
    while (!ended_ && (stream_.avail_in > 0 || stream_.avail_out == 0)) {
      stream_.next_out = out_.data();
      stream_.avail_out = static_cast<uInt>(out_.size());
      const int status = inflate(&stream_, Z_NO_FLUSH);
      if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
        return std::string("the image data is corrupt (zlib: ") +
               (stream_.msg != nullptr ? stream_.msg : "error " + std::to_string(status)) + ")";
      }
      if (auto problem = rows_.consume(out_.data(), out_.size() - stream_.avail_out)) {
        return problem;
      }
      ended_ = status == Z_STREAM_END;
      if (status == Z_BUF_ERROR) break;  // no progress possible: zlib needs the next chunk
    }
    if (ended_ && stream_.avail_in > 0) {
      return std::string("the image data goes on after its zlib stream ends");
    }
    return std::nullopt;
  }

  std::optional<std::string> finish() const {
    if (!rows_.complete()) {
      return std::string("the image data ends before the last row its IHDR declares");
    }
    if (!ended_) return std::string("the zlib stream of the image data is not closed");
    return std::nullopt;
  }

 private:
  RowChecker rows_;
  std::vector<unsigned char> out_;
  z_stream stream_{};
  bool ok_ = false, ended_ = false;
};

bool is_critical(const std::string& type) { return type[0] >= 'A' && type[0] <= 'Z'; }

}  // namespace

std::optional<std::string> png_structure_problem(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;  // the image reader says why it cannot be opened
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  std::array<unsigned char, 8> header{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size()) || header != kPngSignature) {
    return std::nullopt;  // not a PNG
  }
  const std::string file_size = " (the file has " + std::to_string(size) + " bytes)";
  std::vector<unsigned char> buffer(kBuffer);
  Header ihdr;
  std::unique_ptr<ImageData> image_data;
  bool seen_palette = false, idat_run_over = false;
  for (std::uint64_t offset = header.size();;) {
    if (offset == size) return "truncated after byte " + std::to_string(offset) + ", before IEND";
    if (offset + 8 > size || !in.read(reinterpret_cast<char*>(header.data()), 8)) {
      return "truncated inside a chunk header at byte " + std::to_string(offset) + file_size;
    }
    const std::uint32_t length = big_endian(header.data());
    const unsigned char* type_bytes = header.data() + 4;
    const std::string type = chunk_name(type_bytes);
    const std::string at = " at byte " + std::to_string(offset);
    if (type.find('?') != std::string::npos) return "a chunk" + at + " has an invalid type";
    if (length > kMaxChunkLength) return "the " + type + " chunk" + at + " has an invalid length";
    const std::uint64_t end = offset + 12 + length;  // length, type, data, CRC
    if (end > size) return "truncated inside the " + type + " chunk" + at + file_size;
    if (offset == header.size() && type != "IHDR")
      return std::string("it does not start with IHDR");
    if (offset != header.size() && type == "IHDR") return "a second IHDR chunk" + at;
    if (type == "IHDR" && length != 13) {
      return "its IHDR chunk has " + std::to_string(length) + " bytes, expected 13";
    }
    if (type == "IDAT") {
      if (idat_run_over) return "its IDAT chunks are not one run (another IDAT" + at + ")";
      if (ihdr.colour_type == 3 && !seen_palette)
        return std::string("a palette image without PLTE");
      if (!image_data) image_data = std::make_unique<ImageData>(passes_of(ihdr));
    } else if (image_data) {
      idat_run_over = true;
    }
    if (type == "PLTE") seen_palette = true;
    if (is_critical(type) && type != "IHDR" && type != "PLTE" && type != "IDAT" && type != "IEND") {
      return "an unknown critical chunk " + type + at;
    }
    // The data, in pieces: the CRC covers type and data; IHDR is read whole, IDAT inflated.
    std::uint32_t crc = crc32(0L, type_bytes, 4);
    for (std::uint32_t left = length; left > 0;) {
      const std::size_t piece = std::min<std::size_t>(left, buffer.size());
      if (!in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(piece))) {
        return "truncated inside the " + type + " chunk" + at + file_size;
      }
      crc = crc32(crc, buffer.data(), static_cast<uInt>(piece));
      if (type == "IHDR") {
        if (auto problem = read_header(buffer.data(), ihdr)) return problem;
      }
      if (type == "IDAT") {
        if (auto problem = image_data->feed(buffer.data(), piece)) return problem;
      }
      left -= static_cast<std::uint32_t>(piece);
    }
    std::array<unsigned char, 4> stored{};
    if (!in.read(reinterpret_cast<char*>(stored.data()), 4)) {
      return "truncated inside the " + type + " chunk" + at + file_size;
    }
    if (big_endian(stored.data()) != crc) return "the " + type + " chunk" + at + " fails its CRC";
    if (type == "IEND") {
      if (!image_data) return std::string("it has no IDAT chunk");
      if (auto problem = image_data->finish()) return problem;
      if (end != size) {
        return std::to_string(size - end) + " bytes follow its IEND chunk" + file_size;
      }
      return std::nullopt;
    }
    offset = end;
  }
}

std::string png_colour_type_name(int colour_type) {
  switch (colour_type) {
    case 0:
      return "grey";
    case 2:
      return "RGB";
    case 3:
      return "palette";
    case 4:
      return "grey + alpha";
    case 6:
      return "RGBA";
  }
  return "colour type " + std::to_string(colour_type);
}

PngHeaderResult read_png_header(const std::filesystem::path& path) {
  PngHeaderResult result;
  std::ifstream in(path, std::ios::binary);
  unsigned char d[33];
  in.read(reinterpret_cast<char*>(d), sizeof d);
  const std::streamsize got = in ? std::streamsize(sizeof d) : in.gcount();
  if (got < 8 || !std::equal(kPngSignature.begin(), kPngSignature.end(), d)) return result;
  result.status = PngHeaderStatus::kBad;
  if (got < 33) {
    result.problem = "the file ends inside its IHDR chunk";
    return result;
  }
  if (big_endian(d + 8) != 13 || chunk_name(d + 12) != "IHDR") {
    result.problem = "the file does not start with an IHDR chunk";
    return result;
  }
  Header h;
  if (const auto problem = read_header(d + 16, h)) {
    result.problem = *problem;
    return result;
  }
  result.status = PngHeaderStatus::kPng;
  result.header.width = static_cast<int>(h.width);
  result.header.height = static_cast<int>(h.height);
  result.header.bits = h.bit_depth;
  result.header.channels = channels_of(h.colour_type);
  result.header.colour_type = h.colour_type;
  return result;
}

}  // namespace ndr
