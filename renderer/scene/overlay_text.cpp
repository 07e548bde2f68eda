#include <ndrender/scene/overlay_text.h>

#include <cstdint>
#include <cstdio>

namespace ndr {

namespace {

std::uint32_t decode(std::string_view text, std::size_t i, std::size_t n) {
  const auto byte = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(text[i + k]));
  };
  if (n == 1) return byte(0);
  std::uint32_t c = byte(0) & (0x7Fu >> n);
  for (std::size_t k = 1; k < n; ++k) c = (c << 6) | (byte(k) & 0x3Fu);
  return c;
}

bool is_control(std::uint32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x2028 || c == 0x2029 ||
         (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0x200E ||
         c == 0x200F || c == 0x061C;
}

}  // namespace

std::string overlay_text_problem(std::string_view text, std::size_t max_chars) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++chars) {
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      return "is not well-formed UTF-8 (at byte " + std::to_string(i + 1) + ")";
    }
    const std::uint32_t c = decode(text, i, n);
    if (is_control(c)) {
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

std::string overlay_text_echo(std::string_view text) {
  // The refused characters as \uXXXX (printable() escapes C0 and C1 but passes the others, such
  // as the bidirectional controls, through), then printable()'s escaping and cut.
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      out += text[i++];
      continue;
    }
    const std::uint32_t c = decode(text, i, n);
    if (c >= 0x80 && is_control(c) && !(c <= 0x9F)) {
      char code[16];
      std::snprintf(code, sizeof code, "\\u%04X", static_cast<unsigned>(c));
      out += code;
    } else {
      out.append(text.substr(i, n));
    }
    i += n;
  }
  return printable(out, 40);
}

void check_overlay_text(std::string_view text, std::size_t max_chars, const SourceLocation& where,
                        const std::string& what) {
  const std::string problem = overlay_text_problem(text, max_chars);
  if (problem.empty()) return;
  throw InputError(where, what + " \"" + overlay_text_echo(text) + "\" " + problem +
                              "; expected printable text of at most " + std::to_string(max_chars) +
                              " characters, without control "
                              "characters");
}

}  // namespace ndr
