#pragma once
// png_structure_problem: whether a PNG file is whole and sound, checked by this project's own code
// before any libpng call sees it:
//  - the signature, then chunks of length · type · data · CRC up to IEND, each CRC right;
//  - an IHDR first, with a valid size, bit depth and colour type (a PLTE before the data of a
//    palette image), and one run of IDAT chunks;
//  - the IDAT data inflates (zlib) to exactly the bytes IHDR declares, row by row (Adam7 passes
//    for an interlaced file), and every row starts with a valid filter type (0–4).
//  - nothing after IEND: a frame with bytes after its end is not one ndrender wrote (libpng
//    itself ignores them).
// That is everything libpng can fail on while decoding, so a file that passes decodes, and a file
// that does not never reaches libpng.
//
// Why before OpenImageIO: on a bad PNG, OIIO 2.4's reader lets libpng print its own
// "libpng error: …" lines on stderr (breaking the one-line error rule) and leaks the message it
// built (tests/lsan.supp). A file cut short by a full disk or a killed writer, or with damaged data
// of the right length, is found here with a one-line reason.
//
// Cost: one sequential pass over the file with 64 KiB buffers, and inflating the image data
// (about 2 ms for a 1920×1080 8-bit RGBA frame of line art); memory stays bounded whatever the
// file says.

#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

// nullopt for a sound PNG, or for a file that is not a PNG at all (no PNG signature: left to the
// image reader); else what is wrong, e.g. "truncated inside the IDAT chunk at byte 40960 (the file
// has 41000 bytes)" or "the image data is corrupt: row 17 has filter type 90 (expected 0 to 4)".
std::optional<std::string> png_structure_problem(const std::filesystem::path& path);

// What the IHDR of a PNG says (the first 33 bytes of the file; nothing else is read).
struct PngHeader {
  int width = 0, height = 0;
  int bits = 0;         // bit depth
  int channels = 0;     // 1 grey (or palette index), 2 grey + alpha, 3 RGB, 4 RGBA
  int colour_type = 0;  // IHDR's: 0 grey, 2 RGB, 3 palette, 4 grey + alpha, 6 RGBA
};
// "grey", "RGB", "palette", "grey + alpha", "RGBA" (or "colour type N").
std::string png_colour_type_name(int colour_type);
enum class PngHeaderStatus { kPng, kNotPng, kBad };
struct PngHeaderResult {
  PngHeaderStatus status = PngHeaderStatus::kNotPng;
  PngHeader header;     // kPng
  std::string problem;  // kBad: e.g. "the file ends inside its IHDR chunk"
};
// kNotPng when the file does not start with the PNG signature (or cannot be opened).
PngHeaderResult read_png_header(const std::filesystem::path& path);

}  // namespace ndr
