#pragma once
// png_structure_problem: whether a PNG file is whole, judged from its chunk layout alone (the
// signature, then chunks of length · type · data · CRC up to IEND), without decoding it.
//
// Why before OpenImageIO: on a cut-off PNG, OIIO 2.4's reader lets libpng print its own
// "libpng error: …" lines on stderr (breaking the one-line error rule) and leaks the message it
// built (tests/lsan.supp). A file cut short by a full disk or a killed writer is found here first
// and never reaches libpng. Reading the chunk headers costs one small read per chunk (about 500
// for a 4 MiB 1080p frame in 8 KiB IDAT chunks), well under a millisecond. CRCs are not checked
// (that is libpng's job when it decodes).

#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

// nullopt for a PNG whose chunks run whole up to IEND (what follows is ignored), or for a file that
// is not a PNG at all (no PNG signature: left to the image reader); else what is wrong, e.g.
// "truncated inside the IDAT chunk at byte 40960 (the file has 41000 bytes)".
std::optional<std::string> png_structure_problem(const std::filesystem::path& path);

}  // namespace ndr
