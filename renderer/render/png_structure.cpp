#include "render/png_structure.h"

#include <array>
#include <cstdint>
#include <fstream>

namespace ndr {

namespace {

constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::uint32_t big_endian(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

// A chunk type as text: four ASCII letters in a valid PNG, anything else shown as '?'.
std::string chunk_name(const unsigned char* type) {
  std::string name(4, '?');
  for (int i = 0; i < 4; ++i) {
    const bool letter = (type[i] >= 'A' && type[i] <= 'Z') || (type[i] >= 'a' && type[i] <= 'z');
    if (letter) name[i] = static_cast<char>(type[i]);
  }
  return name;
}

}  // namespace

std::optional<std::string> png_structure_problem(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;  // the image reader says why it cannot be opened
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  std::array<unsigned char, 8> header{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size()) || header != kSignature) {
    return std::nullopt;  // not a PNG
  }
  const std::string file_size = " (the file has " + std::to_string(size) + " bytes)";
  for (std::uint64_t offset = header.size();;) {
    if (offset == size) return "truncated after byte " + std::to_string(offset) + ", before IEND";
    if (offset + 8 > size || !in.seekg(static_cast<std::streamoff>(offset)) ||
        !in.read(reinterpret_cast<char*>(header.data()), 8)) {
      return "truncated inside a chunk header at byte " + std::to_string(offset) + file_size;
    }
    const std::string type = chunk_name(header.data() + 4);
    const std::uint64_t end = offset + 12 + big_endian(header.data());  // length, type, data, CRC
    if (end > size) {
      return "truncated inside the " + type + " chunk at byte " + std::to_string(offset) +
             file_size;
    }
    if (type == "IEND") return std::nullopt;  // bytes after it are ignored, as libpng does
    offset = end;
  }
}

}  // namespace ndr
