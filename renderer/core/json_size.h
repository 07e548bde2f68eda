#pragma once
// json_size: how many values a JSON text (with comments) holds, counted in one pass over its bytes
// before it is parsed, so that the tree (core/json_reader.h) is allocated once, at its size, and a
// text whose tree is too large is refused before anything is allocated for it.
//
// The count follows the tokens: every '{', '[', number, true, false, null and string that is not
// a key (a key is a string followed by ':') starts one value; strings and comments are skipped
// whole. For valid JSON it is exact; for any other text it is an estimate (the parser then
// reports the syntax error), never more than the text's length.

#include <cstddef>
#include <string>
#include <string_view>

namespace ndr {

struct JsonSize {
  std::size_t values = 0;
  std::size_t strings = 0;  // string values (not keys)
};

JsonSize json_size(std::string_view text);

// The bytes of the tree of `size` (kJsonNodeBytes a value, and a std::string for each string
// value, whose text is at most the text's), and "" when it fits
// kMaxJsonTreeBytes, else "the text holds 134 217 728 values, about 6.0 GiB to read; the limit
// is about 1.5 GiB (48 bytes a value); expected a smaller file".
double json_tree_bytes(const JsonSize& size);
std::string json_tree_problem(const JsonSize& size);

}  // namespace ndr
