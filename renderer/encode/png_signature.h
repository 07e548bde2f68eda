#pragma once
// png_signature: the eight bytes that start every PNG file (PNG specification §5.2), written by
// the PNG writer and checked by the PNG structure check.

#include <array>
#include <cstdint>

namespace ndr {

inline constexpr std::array<std::uint8_t, 8> kPngSignature{0x89, 'P',  'N',  'G',
                                                           '\r', '\n', 0x1A, '\n'};

}  // namespace ndr
