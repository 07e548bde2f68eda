#pragma once
// Adler-32 (RFC 1950 §8.2), the checksum that ends a zlib stream: s1 = 1 + Σ bᵢ and
// s2 = Σ (the s1 after each byte), both mod 65521, as s2 · 65536 + s1.
//
// zlib's adler32() runs at about 3.5 GB/s on this project's machine, a quarter of the time the
// line-art encoder (encode/png_deflate.h) spends on a sparse frame. This one takes 16 bytes at a
// step with SSE2 (the x86-64 baseline, so no dispatch), with the block form of the sums: a block
// of n bytes b₀…bₙ₋₁ adds Σ bᵢ to s1 and n·s1 + Σ (n − i)·bᵢ to s2. Elsewhere it is the plain loop.
// tests/encode/adler32_test.cpp checks it against zlib's at every length and alignment.

#include <cstddef>
#include <cstdint>

namespace ndr {

// The checksum of `size` more bytes after `adler` (1 for an empty stream).
std::uint32_t adler32_update(std::uint32_t adler, const std::uint8_t* data, std::size_t size);

}  // namespace ndr
