#include <ndrender/core/error.h>
#include <ndrender/core/simd.h>
#include <ndrender/encode/png_deflate.h>

#include <algorithm>
#include <bit>
#include <cstring>

#if NDRENDER_X86_SIMD
#include <emmintrin.h>
#endif
#include <ndrender/encode/adler32.h>

namespace ndr {

namespace {

constexpr std::size_t kMinMatch = 3, kMaxMatch = 258;  // RFC 1951 §3.2.5
constexpr std::size_t kWindow = 32768;
constexpr std::size_t kBlockTokens = std::size_t{1} << 16;  // a new block after this many
constexpr int kEndOfBlock = 256;

// RFC 1951 §3.2.5: the length symbols 257–285 and the distance symbols 0–29, with their base
// values and extra bits.
constexpr std::uint16_t kLengthBase[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                           15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                           67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::uint8_t kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                           2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::uint16_t kDistanceBase[30] = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::uint8_t kDistanceExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                             6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order in which the code-length code's lengths are sent (RFC 1951 §3.2.7).
constexpr std::uint8_t kCodeLengthOrder[19] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                               11, 4,  12, 3, 13, 2, 14, 1, 15};

// For each match length 3–258: its symbol's index into kLengthBase.
struct LengthTable {
  std::uint8_t index[kMaxMatch + 1] = {};
  constexpr LengthTable() {
    int s = 0;
    for (std::size_t len = kMinMatch; len <= kMaxMatch; ++len) {
      while (s + 1 < 29 && kLengthBase[s + 1] <= len) ++s;
      index[len] = std::uint8_t(s);
    }
  }
};
constexpr LengthTable kLengths;

// The distance symbol of each distance 1–32768, as zlib indexes it: d − 1 below 256, else
// 256 + (d − 1) / 128 (from 257 on, every symbol's range starts at a multiple of 128, plus 1).
struct DistanceTable {
  std::uint8_t symbol[512] = {};
  constexpr DistanceTable() {
    int s = 0;
    for (std::size_t d = 1; d <= 256; ++d) {
      while (s + 1 < 30 && kDistanceBase[s + 1] <= d) ++s;
      symbol[d - 1] = std::uint8_t(s);
    }
    for (std::size_t k = 2; k < 256; ++k) {
      const std::size_t d = 128 * k + 1;
      while (s + 1 < 30 && kDistanceBase[s + 1] <= d) ++s;
      symbol[256 + k] = std::uint8_t(s);
    }
  }
};
constexpr DistanceTable kDistances;
inline int distance_symbol(std::size_t d) {
  return kDistances.symbol[d <= 256 ? d - 1 : 256 + ((d - 1) >> 7)];
}

// The hashed matches (png_deflate.h): 2^15 entries; a match found there is kept from 5 bytes on
// (4-byte matches at a far distance cost about as many bits as the filtered residuals they
// replace); a row is searched if the row before had at most 1/kDenseRow of its bytes as literals.
constexpr int kHashBits = 15;
constexpr std::size_t kHashedMinMatch = 5;
constexpr std::size_t kDenseRow = 8;
inline std::uint32_t hash4(std::uint32_t v) { return (v * 0x9E3779B1u) >> (32 - kHashBits); }

// The number of equal bytes at a and b, at most `max`; 8 bytes at a time.
inline std::size_t match_length(const std::uint8_t* a, const std::uint8_t* b, std::size_t max) {
  std::size_t k = 0;
  if constexpr (std::endian::native == std::endian::little) {
    for (; k + 8 <= max; k += 8) {
      std::uint64_t x, y;
      std::memcpy(&x, a + k, 8);
      std::memcpy(&y, b + k, 8);
      if (x != y) return k + std::size_t(std::countr_zero(x ^ y) / 8);
    }
  }
  while (k < max && a[k] == b[k]) ++k;
  return k;
}

std::uint32_t reverse_bits(std::uint32_t code, int length) {
  std::uint32_t r = 0;
  for (int i = 0; i < length; ++i) {
    r = (r << 1) | (code & 1);
    code >>= 1;
  }
  return r;
}

// Huffman code lengths for `counts` (symbols with count 0 get length 0), none longer than `limit`.
// At least two symbols must have a count, so that the code is complete (zlib's inflate refuses an
// incomplete one).
//
// The lengths of an optimal code come from the usual two-queue construction over the counts
// sorted ascending. If some are longer than `limit`, they are cut to `limit` and the code is made
// complete again by the Kraft sum Σ 2^(limit − ℓ) = 2^limit: while the sum is too large, one code
// of length `limit` is dropped and a shorter code is split into two one bit longer (which keeps the
// number of codes and lowers the sum by one). The lengths are then handed out shortest first to the
// most frequent symbols.
template <std::size_t N>
void huffman_lengths(const std::array<std::uint32_t, N>& counts, int limit,
                     std::array<std::uint8_t, N>& lengths) {
  lengths.fill(0);
  std::array<std::uint16_t, N> symbols{};
  std::size_t m = 0;
  for (std::size_t s = 0; s < N; ++s) {
    if (counts[s] > 0) symbols[m++] = std::uint16_t(s);
  }
  NDR_DCHECK(m >= 2);
  std::stable_sort(symbols.begin(), symbols.begin() + std::ptrdiff_t(m),
                   [&](std::uint16_t a, std::uint16_t b) { return counts[a] < counts[b]; });
  // Nodes 0..m−1 are the leaves in ascending order, m..2m−2 the internal nodes in the order made
  // (which is ascending too, so the two queues are the two ranges).
  std::array<std::uint64_t, 2 * N> weight{};
  std::array<std::uint16_t, 2 * N> parent{};
  for (std::size_t i = 0; i < m; ++i) weight[i] = counts[symbols[i]];
  std::size_t leaf = 0, inner = m;
  for (std::size_t k = m; k < 2 * m - 1; ++k) {
    std::size_t pick[2];
    for (std::size_t& p : pick) {
      if (leaf < m && (inner >= k || weight[leaf] <= weight[inner])) {
        p = leaf++;
      } else {
        p = inner++;
      }
    }
    weight[k] = weight[pick[0]] + weight[pick[1]];
    parent[pick[0]] = parent[pick[1]] = std::uint16_t(k);
  }
  std::array<std::uint16_t, 2 * N> depth{};
  std::array<std::uint32_t, N + 1> per_length{};  // per_length[ℓ]: codes of length ℓ
  for (std::size_t k = 2 * m - 2; k-- > 0;) {
    depth[k] = std::uint16_t(depth[parent[k]] + 1);
    if (k < m) ++per_length[std::min<std::size_t>(depth[k], std::size_t(limit) + 1)];
  }
  std::uint32_t too_long = 0;
  for (std::size_t k = 0; k < m; ++k) too_long += depth[k] > limit ? 1 : 0;
  if (too_long > 0) {
    per_length[std::size_t(limit)] += per_length[std::size_t(limit) + 1];
    per_length[std::size_t(limit) + 1] = 0;
    std::uint64_t kraft = 0;
    for (int len = 1; len <= limit; ++len) kraft += std::uint64_t(per_length[len]) << (limit - len);
    while (kraft > (std::uint64_t{1} << limit)) {
      --per_length[std::size_t(limit)];
      for (int len = limit - 1; len > 0; --len) {
        if (per_length[std::size_t(len)] > 0) {
          --per_length[std::size_t(len)];
          per_length[std::size_t(len) + 1] += 2;
          break;
        }
      }
      --kraft;
    }
  }
  // Longest codes to the rarest symbols.
  std::size_t next = 0;
  for (int len = limit; len >= 1; --len) {
    for (std::uint32_t i = 0; i < per_length[std::size_t(len)]; ++i) {
      lengths[symbols[next++]] = std::uint8_t(len);
    }
  }
  NDR_DCHECK(next == m);
}

// Canonical codes for `lengths` (RFC 1951 §3.2.2), bit-reversed for sending.
template <std::size_t N, class CodeT>
void canonical_codes(const std::array<std::uint8_t, N>& lengths, std::array<CodeT, N>& codes) {
  std::uint32_t per_length[16] = {};
  for (std::uint8_t len : lengths) ++per_length[len];
  per_length[0] = 0;
  std::uint32_t next[16] = {};
  std::uint32_t code = 0;
  for (int len = 1; len < 16; ++len) {
    code = (code + per_length[len - 1]) << 1;
    next[len] = code;
  }
  for (std::size_t s = 0; s < N; ++s) {
    const int len = lengths[s];
    codes[s].length = std::uint8_t(len);
    codes[s].bits = len > 0 ? std::uint16_t(reverse_bits(next[len]++, len)) : 0;
  }
}

// Gives a table at least two used symbols, so that its code is complete (see huffman_lengths):
// unused symbols get a count of 1 and so a code that is never sent.
template <std::size_t N>
void ensure_two_symbols(std::array<std::uint32_t, N>& counts) {
  std::size_t used = 0;
  for (std::uint32_t c : counts) used += c > 0 ? 1 : 0;
  for (std::size_t s = 0; used < 2; ++s) {
    if (counts[s] == 0) {
      counts[s] = 1;
      ++used;
    }
  }
}

// Writes bits into a buffer sized beforehand: whole 32-bit words as soon as they are full.
class BitWriter {
 public:
  BitWriter(std::uint8_t* out, std::uint64_t bits, int count)
      : out_(out), bits_(bits), count_(count) {}
  void put(std::uint32_t value, int count) {
    bits_ |= std::uint64_t(value) << count_;
    count_ += count;
    if (count_ >= 32) {
      const auto word = static_cast<std::uint32_t>(bits_);
      out_[0] = std::uint8_t(word);
      out_[1] = std::uint8_t(word >> 8);
      out_[2] = std::uint8_t(word >> 16);
      out_[3] = std::uint8_t(word >> 24);
      out_ += 4;
      bits_ >>= 32;
      count_ -= 32;
    }
  }
  template <class CodeT>
  void put_code(const CodeT& code) {
    put(code.bits, code.length);
  }
  std::uint8_t* end() const { return out_; }
  std::uint64_t bits() const { return bits_; }
  int count() const { return count_; }

 private:
  std::uint8_t* out_;
  std::uint64_t bits_;
  int count_;  // < 32 between calls
};

// The buffers of the last encoder that ended on this thread (see png_deflate.h).
struct SpareBuffers {
  std::vector<std::uint32_t> tokens;
  std::unique_ptr<std::uint8_t[]> out;
  std::size_t out_capacity = 0;
  std::unique_ptr<std::uint8_t[]> history;
  std::size_t history_capacity = 0;
  std::unique_ptr<std::uint32_t[]> hash;
};
thread_local SpareBuffers spare;

}  // namespace

PngDeflate::PngDeflate(std::size_t row_bytes, int pixel_bytes, bool search)
    : row_bytes_(row_bytes),
      pixel_bytes_(pixel_bytes),
      up_allowed_(row_bytes <= kWindow),
      search_(search) {
  NDR_DCHECK(row_bytes > 0 && pixel_bytes >= 1 && pixel_bytes <= 8);
  left_symbol_ = distance_symbol(std::size_t(pixel_bytes));
  up_symbol_ = up_allowed_ ? distance_symbol(row_bytes) : 0;
  // Room for the window and a few rows more, so that it slides once every few rows.
  const std::size_t capacity = 4 * kWindow + 2 * row_bytes;
  if (spare.history_capacity >= capacity) {
    history_ = std::move(spare.history);
    history_capacity_ = spare.history_capacity;
    spare.history_capacity = 0;
  } else {
    history_.reset(new std::uint8_t[capacity]);
    history_capacity_ = capacity;
  }
  if (search_) {
    hash_ = spare.hash ? std::move(spare.hash)
                       : std::unique_ptr<std::uint32_t[]>(new std::uint32_t[1u << kHashBits]);
    std::fill_n(hash_.get(), 1u << kHashBits, 0u);  // every entry: stream position 0
  }
  tokens_ = std::move(spare.tokens);
  tokens_.clear();
  tokens_.reserve(kBlockTokens + row_bytes);
  out_ = std::move(spare.out);
  out_capacity_ = out_ ? spare.out_capacity : 0;
  // RFC 1950: CM 8 (deflate) with a 32 KiB window, no dictionary, FLEVEL 0; 0x7801 % 31 == 0.
  push_byte(0x78);
  push_byte(0x01);
}

PngDeflate::~PngDeflate() {
  if (out_capacity_ >= spare.out_capacity) {
    spare.out = std::move(out_);
    spare.out_capacity = out_capacity_;
  }
  if (tokens_.capacity() >= spare.tokens.capacity()) spare.tokens = std::move(tokens_);
  if (history_capacity_ >= spare.history_capacity) {
    spare.history = std::move(history_);
    spare.history_capacity = history_capacity_;
  }
  if (hash_) spare.hash = std::move(hash_);
}

std::uint8_t* PngDeflate::reserve(std::size_t n) {
  if (out_capacity_ - out_size_ < n) {
    const std::size_t capacity = std::max(out_size_ + n, 2 * out_capacity_);
    std::unique_ptr<std::uint8_t[]> bigger(new std::uint8_t[capacity]);
    if (out_size_ > 0) std::memcpy(bigger.get(), out_.get(), out_size_);
    out_ = std::move(bigger);
    out_capacity_ = capacity;
  }
  return out_.get() + out_size_;
}

void PngDeflate::take(std::size_t n) {
  NDR_DCHECK(n <= out_size_);
  std::memmove(out_.get(), out_.get() + n, out_size_ - n);
  out_size_ -= n;
}

// Room for the next row at the history's end, sliding the last 32 KiB to the front if needed.
std::uint8_t* PngDeflate::next_row() {
  if (history_capacity_ - history_size_ < row_bytes_) {
    const std::size_t keep = std::min(history_size_, kWindow);
    std::memmove(history_.get(), history_.get() + history_size_ - keep, keep);
    history_start_ += history_size_ - keep;
    history_size_ = keep;
  }
  return history_.get() + history_size_;
}

void PngDeflate::add_match(std::size_t length, std::size_t distance, int distance_symbol) {
  tokens_.push_back(std::uint32_t(distance) << 16 | std::uint32_t(length));
  ++literal_counts_[257 + std::size_t(kLengths.index[length])];
  ++distance_counts_[std::size_t(distance_symbol)];
}

// The match at s (history index `at`) with the last position of the same hash, at most `max`
// bytes, or 0 if it has fewer than 4 equal bytes; records `at` as that hash's last position.
[[gnu::always_inline]] inline std::size_t PngDeflate::hashed_match(const std::uint8_t* s,
                                                                   std::size_t at, std::size_t max,
                                                                   std::size_t& distance) {
  if (max < 4) return 0;
  std::uint32_t v, w;
  std::memcpy(&v, s, 4);
  std::uint32_t& entry = hash_[hash4(v)];
  const auto here = static_cast<std::uint32_t>(history_start_ + at);
  const std::uint32_t d = here - entry;
  entry = here;
  if (d == 0 || d > std::min(kWindow, at)) return 0;
  std::memcpy(&w, s - d, 4);
  if (w != v) return 0;
  distance = d;
  const std::size_t len = 4 + match_length(s + 4, s + 4 - d, max - 4);
  return len >= kHashedMinMatch ? len : 0;
}

void PngDeflate::add_row(const std::uint8_t* row) {
  std::memcpy(next_row(), row, row_bytes_);
  add_row();
}

void PngDeflate::add_row() {
  const std::size_t n = row_bytes_;
  const std::size_t bpp = std::size_t(pixel_bytes_);
  const std::uint8_t* row = history_.get() + history_size_;
  const std::size_t at = history_size_;  // the row's index in the history
  const std::uint8_t* above = at >= n && up_allowed_ ? row - n : nullptr;
  const bool up = above != nullptr;
  // Dense rows (as the row before was) have few repeats at other distances worth the look-ups.
  const bool search = search_ && literals_in_row_ * kDenseRow <= n;
  const std::size_t tokens_before = tokens_.size();
  std::size_t matches = 0;
  std::size_t distance = 0;
#if NDRENDER_X86_SIMD
  const bool sse2 = simd_level() >= SimdLevel::kSse2;
#endif
  for (std::size_t p = 0; p < n;) {
#if NDRENDER_X86_SIMD
    // Dense line art: the next 16 bytes against both sources at once. Bit j of `starts` is set
    // where 3 bytes from p + j on equal those of one source, the least a match needs; the bytes
    // before the first such j are literals for both sources, which the byte-by-byte search below
    // would find too.
    if (sse2 && p >= bpp && p + 16 <= n) {
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + p));
      const auto equal = [&bytes](const std::uint8_t* source) {
        const __m128i other = _mm_loadu_si128(reinterpret_cast<const __m128i*>(source));
        const auto m = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, other)));
        return m & m >> 1 & m >> 2;
      };
      const unsigned starts = (equal(row + p - bpp) | (up ? equal(above + p) : 0u)) & 0x3fffu;
      const std::size_t literals = starts != 0 ? std::size_t(std::countr_zero(starts)) : 14;
      std::size_t i = 0, len = 0;
      for (; i < literals; ++i) {
        if (search) {
          const std::size_t q = p + i;
          len = hashed_match(row + q, at + q, std::min(kMaxMatch, n - q), distance);
          if (len > 0) break;
        }
        add_literal(row[p + i]);
      }
      if (len > 0) {
        add_match(len, distance, distance_symbol(distance));
        ++matches;
        p += i + len;
        continue;
      }
      p += literals;
      if (literals > 0) continue;
    }
#endif
    const std::size_t max = std::min(kMaxMatch, n - p);
    std::size_t run = 0, same_as_above = 0;
    if (p >= bpp && row[p] == row[p - bpp]) run = match_length(row + p, row + p - bpp, max);
    if (up && row[p] == above[p]) same_as_above = match_length(row + p, above + p, max);
    std::size_t len = std::max(run, same_as_above);
    if (len >= kMinMatch) {
      const bool from_above = same_as_above > run;
      add_match(len, from_above ? n : bpp, from_above ? up_symbol_ : left_symbol_);
      ++matches;
      p += len;
      continue;
    }
    if (search && (len = hashed_match(row + p, at + p, max, distance)) > 0) {
      add_match(len, distance, distance_symbol(distance));
      ++matches;
      p += len;
      continue;
    }
    add_literal(row[p]);
    ++p;
  }
  history_size_ += n;
  literals_in_row_ = tokens_.size() - tokens_before - matches;
  adler_ = adler32_update(adler_, row, n);
  if (tokens_.size() >= kBlockTokens) emit_block(false);
}

void PngDeflate::finish() {
  emit_block(true);
  // The rest of the last byte is padding (RFC 1951 §3.2.3: the stream ends on a byte boundary).
  for (; bit_count_ > 0; bit_count_ -= 8) {
    push_byte(std::uint8_t(bit_buffer_));
    bit_buffer_ >>= 8;
  }
  bit_count_ = 0;
  for (int shift = 24; shift >= 0; shift -= 8) push_byte(std::uint8_t(adler_ >> shift));
}

namespace {

// The code lengths `lengths[0 … count)` as code-length symbols (RFC 1951 §3.2.7): 0–15 a length,
// 16 the previous one 3–6 times (2 extra bits), 17 zero 3–10 times (3 bits), 18 zero 11–138
// times (7 bits); `counts` gets each symbol's count.
struct CodeLengthSymbol {
  std::uint8_t symbol, extra;
};
void code_length_symbols(const std::uint8_t* all, std::size_t total,
                         std::vector<CodeLengthSymbol>& symbols,
                         std::array<std::uint32_t, 19>& cl_counts) {
  symbols.clear();
  symbols.reserve(total);
  const auto emit = [&](std::uint8_t symbol, std::uint8_t extra) {
    symbols.push_back({symbol, extra});
    ++cl_counts[symbol];
  };
  for (std::size_t i = 0; i < total;) {
    const std::uint8_t v = all[i];
    std::size_t run = 1;
    while (i + run < total && all[i + run] == v) ++run;
    i += run;
    if (v == 0) {
      while (run >= 11) {
        const std::size_t r = std::min<std::size_t>(run, 138);
        emit(18, std::uint8_t(r - 11));
        run -= r;
      }
      if (run >= 3) {
        emit(17, std::uint8_t(run - 3));
        run = 0;
      }
    } else {
      emit(v, 0);
      --run;
      while (run >= 3) {
        const std::size_t r = std::min<std::size_t>(run, 6);
        emit(16, std::uint8_t(r - 3));
        run -= r;
      }
    }
    for (; run > 0; --run) emit(v, 0);
  }
}

}  // namespace

// RFC 1951 §3.2.7: the header (BFINAL, BTYPE 2), the code lengths of both codes run-length coded
// with the code-length code, then the tokens and the end of the block.
void PngDeflate::emit_block(bool final) {
  literal_counts_[kEndOfBlock] = 1;
  ensure_two_symbols(literal_counts_);
  ensure_two_symbols(distance_counts_);
  std::array<std::uint8_t, 286> literal_lengths{};
  std::array<std::uint8_t, 30> distance_lengths{};
  huffman_lengths(literal_counts_, 15, literal_lengths);
  huffman_lengths(distance_counts_, 15, distance_lengths);
  std::array<Code, 286> literal_codes{};
  std::array<Code, 30> distance_codes{};
  canonical_codes(literal_lengths, literal_codes);
  canonical_codes(distance_lengths, distance_codes);

  std::size_t hlit = 286, hdist = 30;
  while (hlit > 257 && literal_lengths[hlit - 1] == 0) --hlit;
  while (hdist > 1 && distance_lengths[hdist - 1] == 0) --hdist;
  std::uint8_t all[286 + 30];
  std::copy_n(literal_lengths.begin(), hlit, all);
  std::copy_n(distance_lengths.begin(), hdist, all + hlit);
  const std::size_t total = hlit + hdist;

  std::vector<CodeLengthSymbol> symbols;
  std::array<std::uint32_t, 19> cl_counts{};
  code_length_symbols(all, total, symbols, cl_counts);
  ensure_two_symbols(cl_counts);
  std::array<std::uint8_t, 19> cl_lengths{};
  huffman_lengths(cl_counts, 7, cl_lengths);
  std::array<Code, 19> cl_codes{};
  canonical_codes(cl_lengths, cl_codes);
  std::size_t hclen = 19;
  while (hclen > 4 && cl_lengths[kCodeLengthOrder[hclen - 1]] == 0) --hclen;

  // At most 17 bits of header, 19 × 3 bits of code-length lengths, 7 + 7 bits per code length
  // (316 of them), then per token at most 15 + 5 + 15 + 13 bits, and the end of the block: 6
  // bytes a token and 1 KiB cover it, with 4 bytes of slack for the last word.
  BitWriter bits(reserve(1024 + 6 * tokens_.size()), bit_buffer_, bit_count_);
  const auto put = [&bits](std::uint32_t value, int count) { bits.put(value, count); };
  const auto put_code = [&bits](const Code& code) { bits.put_code(code); };
  put(final ? 1 : 0, 1);
  put(2, 2);  // dynamic Huffman codes
  put(std::uint32_t(hlit - 257), 5);
  put(std::uint32_t(hdist - 1), 5);
  put(std::uint32_t(hclen - 4), 4);
  for (std::size_t i = 0; i < hclen; ++i) put(cl_lengths[kCodeLengthOrder[i]], 3);
  static constexpr int kRepeatExtraBits[3] = {2, 3, 7};
  for (const CodeLengthSymbol& s : symbols) {
    put_code(cl_codes[s.symbol]);
    if (s.symbol >= 16) put(s.extra, kRepeatExtraBits[s.symbol - 16]);
  }

  for (const std::uint32_t t : tokens_) {
    if (t < 256) {
      put_code(literal_codes[t]);
      continue;
    }
    const std::size_t len = t & 0xffff, distance = t >> 16;
    const int li = kLengths.index[len];
    put_code(literal_codes[257 + std::size_t(li)]);
    if (kLengthExtra[li] > 0) put(std::uint32_t(len - kLengthBase[li]), kLengthExtra[li]);
    const auto ds = std::size_t(distance_symbol(distance));
    put_code(distance_codes[ds]);
    if (kDistanceExtra[ds] > 0)
      put(std::uint32_t(distance - kDistanceBase[ds]), kDistanceExtra[ds]);
  }
  put_code(literal_codes[kEndOfBlock]);
  out_size_ = std::size_t(bits.end() - out_.get());
  bit_buffer_ = bits.bits();
  bit_count_ = bits.count();

  tokens_.clear();
  literal_counts_.fill(0);
  distance_counts_.fill(0);
}

}  // namespace ndr
