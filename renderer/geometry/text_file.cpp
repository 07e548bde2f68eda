#include "geometry/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ndr {

std::string read_text_file(const std::filesystem::path& path, const std::string& what,
                           const SourceLocation& where) {
  std::error_code ec;
  SourceLocation at = where;
  if (at.file.empty()) at.file = path.string();
  if (!std::filesystem::exists(path, ec))
    throw InputError(
        at,
        "cannot find the " + what + " '" + path.string() + "'; expected an existing file" +
            (path.is_relative() ? " (relative paths are taken from the scene file's folder)" : ""));
  if (std::filesystem::is_directory(path, ec))
    throw InputError(at, "the " + what + " '" + path.string() + "' is a folder; expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(
        at, "cannot open the " + what + " '" + path.string() + "': " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(at, "cannot read the " + what + " '" + path.string() + "'");
  return buffer.str();
}

TextPosition text_position(std::string_view text, std::size_t byte) {
  TextPosition p;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((c & 0xC0) != 0x80) {  // UTF-8 continuation bytes do not start a new column
      ++p.column;
    }
  }
  return p;
}

}  // namespace ndr
