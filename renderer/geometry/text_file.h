#pragma once
// Reading a whole input text file, with the error a user understands when it cannot be read, and
// the 1-based line:column of a byte offset (columns count UTF-8 code points, as editors do).

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"

namespace ndr {

// Throws InputError at `where` (the place that named the file) if it is missing or unreadable;
// `what` says what kind of file it is, e.g. "OFF file".
std::string read_text_file(const std::filesystem::path& path, const std::string& what,
                           const SourceLocation& where = {});

struct TextPosition {
  int line = 1;
  int column = 1;
};

// The position of text[byte] (0-based byte offset; offsets past the end give the end).
TextPosition text_position(std::string_view text, std::size_t byte);

}  // namespace ndr
