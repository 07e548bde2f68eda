#pragma once
// JsonSourceMap: where each value of a JSON-with-comments text is, by JSON pointer (RFC 6901).
//
// nlohmann::json 3.11 reports line:column only for syntax errors; every later error (a wrong
// type, an unknown key, a value out of range) needs this table to point at the text. It is built
// by a small scanner over the already-validated text that follows the same grammar: strings with
// escapes (keys are decoded, so they match nlohmann's keys), numbers and literals, and the
// comments `// …` and `/* … */` that `ignore_comments` accepts. Columns count UTF-8 code points.

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/input_file.h"

namespace ndr {

class JsonSourceMap {
 public:
  struct Entry {
    TextPosition value;  // first character of the value
    TextPosition key;    // first character (the quote) of the member's key; == value for array
                         // elements and the root
  };
  struct DuplicateKey {
    std::string pointer;  // the later occurrence
    TextPosition first;   // where the key was first given
    TextPosition again;
  };

  // Precondition: `text` is valid JSON with comments (nlohmann accepted it).
  static JsonSourceMap scan(std::string_view text);

  // The entry of `pointer` ("" is the root), or the nearest enclosing value that has one.
  Entry find(const std::string& pointer) const;
  const std::vector<DuplicateKey>& duplicate_keys() const { return duplicates_; }

  // RFC 6901 escaping of one reference token: '~' → "~0", '/' → "~1".
  static std::string escape(std::string_view token);
  // How a message names the value at `pointer`: the key it belongs to with the array indices
  // below it, e.g. "/objects/0/keys/1/rotations/0/2" → "\"rotations\"[0][2]"; "" → "the scene".
  static std::string value_name(const std::string& pointer);

 private:
  std::unordered_map<std::string, Entry> entries_;
  std::vector<DuplicateKey> duplicates_;
};

}  // namespace ndr
