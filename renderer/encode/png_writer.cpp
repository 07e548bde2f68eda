#include <ndrender/core/error.h>
#include <ndrender/encode/png_row_filter.h>
#include <ndrender/encode/png_signature.h>
#include <ndrender/encode/png_writer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ndr {

namespace {

void put32(std::uint8_t* p, std::uint32_t v) {
  p[0] = std::uint8_t(v >> 24);
  p[1] = std::uint8_t(v >> 16);
  p[2] = std::uint8_t(v >> 8);
  p[3] = std::uint8_t(v);
}

int colour_type_of(int channels) {
  switch (channels) {
    case 1:
      return 0;
    case 2:
      return 4;
    case 3:
      return 2;
    default:
      return 6;
  }
}

}  // namespace

PngWriter::PngWriter(AtomicFile& file, const PngFormat& format) : file_(file), format_(format) {
  if (format.width < 1 || format.height < 1 || format.channels < 1 || format.channels > 4 ||
      (format.bits != 8 && format.bits != 16)) {
    throw OutputError(file.target().string(),
                      "cannot write a PNG of " + std::to_string(format.width) + "×" +
                          std::to_string(format.height) + " pixels, " +
                          std::to_string(format.channels) + " channels of " +
                          std::to_string(format.bits) + " bits");
  }
  pixel_bytes_ = format.channels * format.bits / 8;
  row_bytes_ = std::size_t(format.width) * std::size_t(pixel_bytes_);
  row_.assign(row_bytes_ + 1, 0);
  previous_.assign(row_bytes_ + 1, 0);
  filtered_.assign(row_bytes_ + 1, 0);
  out_.resize(kIdatBytes);
  file_.write(
      std::string_view(reinterpret_cast<const char*>(kPngSignature.data()), kPngSignature.size()));
  std::uint8_t ihdr[13];
  put32(ihdr, std::uint32_t(format.width));
  put32(ihdr + 4, std::uint32_t(format.height));
  ihdr[8] = std::uint8_t(format.bits);
  ihdr[9] = std::uint8_t(colour_type_of(format.channels));
  ihdr[10] = 0;  // deflate
  ihdr[11] = 0;  // adaptive filtering (per-row filter bytes)
  ihdr[12] = 0;  // not interlaced
  chunk("IHDR", ihdr, sizeof ihdr);
  // sRGB with the gAMA and cHRM that libpng writes beside it for readers that ignore sRGB.
  std::uint8_t gama[4];
  put32(gama, 45455);
  chunk("gAMA", gama, 4);
  const std::uint8_t srgb = 3;
  chunk("sRGB", &srgb, 1);
  constexpr std::uint32_t kChrm[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
  std::uint8_t chrm[32];
  for (int i = 0; i < 8; ++i) put32(chrm + 4 * i, kChrm[i]);
  chunk("cHRM", chrm, sizeof chrm);
  const std::uint8_t offs[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  chunk("oFFs", offs, sizeof offs);
  if (format.dpi > 0) {
    const auto per_metre = static_cast<std::uint32_t>(std::lround(format.dpi / 0.0254));
    std::uint8_t phys[9];
    put32(phys, per_metre);
    put32(phys + 4, per_metre);
    phys[8] = 1;  // metres
    chunk("pHYs", phys, sizeof phys);
  }
  static constexpr char kText[] = "oiio:ColorSpace\0sRGB";
  chunk("tEXt", reinterpret_cast<const std::uint8_t*>(kText), sizeof kText - 1);
  if (format.compression.encoder == PngEncoder::kLineArt) {
    line_art_ =
        std::make_unique<PngDeflate>(row_bytes_ + 1, pixel_bytes_, format.compression.search);
    return;
  }
  if (format.compression.encoder == PngEncoder::kSmall) {
    small_ = std::make_unique<PngSmallEncoder>(row_bytes_, std::size_t(pixel_bytes_),
                                               std::size_t(format.height));
    return;
  }
  // zlib last: a write above that fails (a full disk) throws from this constructor, and the
  // destructor, which ends the stream, runs only for a constructed writer.
  // zlib's default window and memory; Z_RLE needs neither its hash chains nor a lazy search.
  if (deflateInit2(&zs_, format.compression.level, Z_DEFLATED, 15, 8,
                   format.compression.strategy) != Z_OK) {
    throw OutputError(file.target().string(), "cannot start zlib");
  }
  zs_open_ = true;
  zs_.next_out = out_.data();
  zs_.avail_out = static_cast<uInt>(out_.size());
}

PngWriter::~PngWriter() {
  if (zs_open_) deflateEnd(&zs_);
}

void PngWriter::chunk(const char* type, const std::uint8_t* data, std::size_t size) {
  std::uint8_t head[8];
  put32(head, static_cast<std::uint32_t>(size));
  std::memcpy(head + 4, type, 4);
  uLong crc = crc32(0L, head + 4, 4);
  if (size > 0) crc = crc32(crc, data, static_cast<uInt>(size));
  std::uint8_t tail[4];
  put32(tail, static_cast<std::uint32_t>(crc));
  file_.write(std::string_view(reinterpret_cast<const char*>(head), 8));
  if (size > 0) file_.write(std::string_view(reinterpret_cast<const char*>(data), size));
  file_.write(std::string_view(reinterpret_cast<const char*>(tail), 4));
}

void PngWriter::deflate_row(int flush) {
  for (;;) {
    const int rc = deflate(&zs_, flush);
    if (rc == Z_STREAM_ERROR) throw OutputError(file_.target().string(), "zlib failed");
    if (rc == Z_STREAM_END) return;  // finish() writes what is left in out_
    if (zs_.avail_out == 0) {        // a full IDAT chunk
      chunk("IDAT", out_.data(), out_.size());
      zs_.next_out = out_.data();
      zs_.avail_out = static_cast<uInt>(out_.size());
      continue;
    }
    if (flush != Z_FINISH && zs_.avail_in == 0) return;
    if (rc == Z_BUF_ERROR) throw OutputError(file_.target().string(), "zlib made no progress");
  }
}

// The line-art encoder's output as full IDAT chunks; with `all`, the rest too.
void PngWriter::write_full_idat_chunks(bool all) {
  PngDeflate& out = *line_art_;
  std::size_t done = 0;
  while (out.size() - done >= kIdatBytes) {
    chunk("IDAT", out.data() + done, kIdatBytes);
    done += kIdatBytes;
  }
  if (all && out.size() > done) {
    chunk("IDAT", out.data() + done, out.size() - done);
    done = out.size();
  }
  out.take(done);
}

// The row just filled, filtered by the chosen filter, filter byte first, in `out` (row_bytes_ + 1
// bytes) or, unfiltered, where it is; remembers its raw samples for the next row's filters.
const std::uint8_t* PngWriter::filtered_row(std::uint8_t* out) {
  std::uint8_t* in = row_.data();
  const std::uint8_t* s = in + 1;
  const std::size_t n = row_bytes_, bpp = std::size_t(pixel_bytes_);
  const std::uint8_t* above = rows_written_ > 0 ? previous_.data() + 1 : nullptr;
  switch (format_.compression.filter) {
    case PngFilter::kNone:
      in[0] = 0;
      return in;
    case PngFilter::kSub:
      filter_row(PngFilterType::kSub, s, above, n, bpp, out);
      break;
    case PngFilter::kUp:
      filter_row(PngFilterType::kUp, s, above, n, bpp, out);
      break;
    case PngFilter::kPaeth:
      filter_row(above ? PngFilterType::kPaeth : PngFilterType::kSub, s, above, n, bpp, out);
      break;
    case PngFilter::kAdaptive:
      // For the line-art encoder, the heuristic chooses on every kChooseEvery-th row and rows
      // equal to the one above (its first test: Up's zeros); the rows between keep the last
      // choice (neighbouring rows of line art choose alike, and the sums cost more than the
      // filter).
      if (line_art_ && above && rows_written_ % kChooseEvery != 0 &&
          std::memcmp(s, above, n) != 0) {
        filter_row(last_filter_, s, above, n, bpp, out);
      } else {
        last_filter_ = filter_row_adaptive(s, above, n, bpp, out);
      }
      break;
  }
  row_.swap(previous_);  // the next row is written into the other buffer
  return out;
}

void PngWriter::write_row() {
  NDR_DCHECK(rows_written_ < format_.height);
  if (small_) {
    small_->add_row(row_.data() + 1);
    ++rows_written_;
    return;
  }
  if (line_art_) {
    // Filtered straight into the encoder's history.
    std::uint8_t* next = line_art_->next_row();
    const std::uint8_t* in = filtered_row(next);
    if (in != next) std::memcpy(next, in, row_bytes_ + 1);
    line_art_->add_row();
    ++rows_written_;
    if (line_art_->size() >= kIdatBytes) write_full_idat_chunks(false);
    return;
  }
  const std::uint8_t* in = filtered_row(filtered_.data());
  zs_.next_in = const_cast<std::uint8_t*>(in);
  zs_.avail_in = static_cast<uInt>(row_bytes_ + 1);
  deflate_row(Z_NO_FLUSH);
  ++rows_written_;
}

void PngWriter::finish() {
  NDR_DCHECK(rows_written_ == format_.height);
  if (line_art_) {
    line_art_->finish();
    write_full_idat_chunks(true);
    chunk("IEND", nullptr, 0);
    return;
  }
  if (small_) {
    std::vector<std::uint8_t> data;
    try {
      data = small_->finish();
    } catch (const std::runtime_error& e) {
      throw OutputError(file_.target().string(), e.what());
    }
    for (std::size_t at = 0; at < data.size(); at += kIdatBytes) {
      chunk("IDAT", data.data() + at, std::min(kIdatBytes, data.size() - at));
    }
    chunk("IEND", nullptr, 0);
    return;
  }
  zs_.next_in = nullptr;
  zs_.avail_in = 0;
  deflate_row(Z_FINISH);
  const std::size_t rest = out_.size() - zs_.avail_out;
  if (rest > 0) chunk("IDAT", out_.data(), rest);
  deflateEnd(&zs_);
  zs_open_ = false;
  chunk("IEND", nullptr, 0);
}

void write_png_file(const std::filesystem::path& target, const PngFormat& format,
                    const std::uint8_t* pixels) {
  AtomicFile file(target);
  PngWriter png(file, format);
  NDR_DCHECK(format.bits == 8);
  const std::size_t row_bytes = std::size_t(format.width) * std::size_t(format.channels);
  for (int y = 0; y < format.height; ++y) {
    std::memcpy(png.row(), pixels + std::size_t(y) * row_bytes, row_bytes);
    png.write_row();
  }
  png.finish();
  file.commit();
}

}  // namespace ndr
