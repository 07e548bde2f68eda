#include <ndrender/scene/overlay_text.h>

#include <cstdint>
#include <cstdio>

namespace ndr {

std::string overlay_text_problem(std::string_view text, std::size_t max_chars) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++chars) {
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      return "is not well-formed UTF-8 (at byte " + std::to_string(i + 1) + ")";
    }
    const std::uint32_t c = utf8_code_point(text, i, n);
    if (is_noncharacter(c)) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(c));
      return std::string("holds the noncharacter ") + code + " at character " +
             std::to_string(chars + 1);
    }
    if (is_control_character(c)) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(c));
      return std::string("holds the control character ") + code + " at character " +
             std::to_string(chars + 1);
    }
    i += n;
  }
  if (chars > max_chars) {
    return "is " + std::to_string(chars) + " characters long; the limit is " +
           std::to_string(max_chars);
  }
  return {};
}

std::string overlay_text_echo(std::string_view text) { return printable(text, 40); }

void check_overlay_text(std::string_view text, std::size_t max_chars, const SourceLocation& where,
                        const std::string& what) {
  const std::string problem = overlay_text_problem(text, max_chars);
  if (problem.empty()) return;
  throw InputError(where, what + " \"" + overlay_text_echo(text) + "\" " + problem +
                              "; expected printable text of at most " + std::to_string(max_chars) +
                              " characters, without control characters or noncharacters");
}

}  // namespace ndr
