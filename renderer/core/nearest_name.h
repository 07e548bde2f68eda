#pragma once
// nearest_name: the candidate closest to a misspelt word, by edit distance (Levenshtein, with a
// transposition counted as one edit), for "did you mean …?" in error messages. Only candidates
// within max(2, length/3) edits count, so unrelated words get no suggestion.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ndr {

std::size_t edit_distance(std::string_view a, std::string_view b);
std::optional<std::string> nearest_name(std::string_view word,
                                        const std::vector<std::string>& candidates);

}  // namespace ndr
