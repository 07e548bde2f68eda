#include <libdeflate.h>
#include <ndrender/core/error.h>
#include <ndrender/encode/png_row_filter.h>
#include <ndrender/encode/png_small_encoder.h>

#include <cstring>
#include <memory>
#include <stdexcept>

namespace ndr {

namespace {

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// `data` as a zlib stream at `level`.
std::vector<std::uint8_t> zlib_compress(const std::vector<std::uint8_t>& data, int level) {
  std::unique_ptr<libdeflate_compressor, CompressorDeleter> c(libdeflate_alloc_compressor(level));
  if (!c) throw std::runtime_error("cannot start libdeflate (out of memory)");
  std::vector<std::uint8_t> out(libdeflate_zlib_compress_bound(c.get(), data.size()));
  const std::size_t n =
      libdeflate_zlib_compress(c.get(), data.data(), data.size(), out.data(), out.size());
  NDR_DCHECK(n > 0);  // the bound always suffices
  out.resize(n);
  return out;
}

}  // namespace

PngSmallEncoder::PngSmallEncoder(std::size_t row_bytes, std::size_t pixel_bytes, std::size_t rows)
    : row_bytes_(row_bytes), pixel_bytes_(pixel_bytes) {
  plain_.reserve((row_bytes + 1) * rows);
  adaptive_.reserve((row_bytes + 1) * rows);
}

void PngSmallEncoder::add_row(const std::uint8_t* row) {
  const std::size_t stride = row_bytes_ + 1;
  // The row above, raw: the plain candidate holds it after its filter byte.
  const std::uint8_t* above = rows_ > 0 ? plain_.data() + (rows_ - 1) * stride + 1 : nullptr;
  adaptive_.resize(adaptive_.size() + stride);
  filter_row_adaptive(row, above, row_bytes_, pixel_bytes_, adaptive_.data() + rows_ * stride);
  plain_.push_back(0);
  plain_.insert(plain_.end(), row, row + row_bytes_);
  ++rows_;
}

std::vector<std::uint8_t> PngSmallEncoder::finish() {
  const std::size_t plain = zlib_compress(plain_, kProbeLevel).size();
  const std::size_t adaptive = zlib_compress(adaptive_, kProbeLevel).size();
  filtered_ = adaptive < plain;
  std::vector<std::uint8_t> out = zlib_compress(filtered_ ? adaptive_ : plain_, kLevel);
  std::vector<std::uint8_t>().swap(plain_);
  std::vector<std::uint8_t>().swap(adaptive_);
  return out;
}

}  // namespace ndr
