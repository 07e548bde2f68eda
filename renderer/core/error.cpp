#include <ndrender/core/error.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace ndr {

std::string SourceLocation::to_string() const {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on `s += ":" + x`.
  // The file and the pointer are quoted values: escaped, and cut so that a 3 MB key or a
  // 4 000-byte path cannot make the message that long.
  std::string s = file.empty() ? std::string("<input>") : printable(file, kMaxQuotedPathChars);
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  if (!json_path.empty()) s.append(": ").append(printable(json_path, kMaxQuotedPathChars));
  return s;
}

InputError::InputError(const SourceLocation& where, const std::string& message)
    : Error(ExitCode::kBadInput, where.to_string() + ": " + message),
      where_(where),
      message_(message) {}

std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  const std::size_t n = c < 0x80           ? 1
                        : (c >> 5) == 0x6  ? 2
                        : (c >> 4) == 0xE  ? 3
                        : (c >> 3) == 0x1E ? 4
                                           : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  if (n == 2 && c < 0xC2) return 0;                          // overlong
  if (n == 3 && c == 0xE0 && byte(i + 1) < 0xA0) return 0;   // overlong
  if (n == 3 && c == 0xED && byte(i + 1) >= 0xA0) return 0;  // a surrogate
  if (n == 4 &&
      (c > 0xF4 || (c == 0xF0 && byte(i + 1) < 0x90) || (c == 0xF4 && byte(i + 1) >= 0x90)))
    return 0;
  return n;
}

std::uint32_t utf8_code_point(std::string_view text, std::size_t i, std::size_t n) {
  const auto byte = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(text[i + k]));
  };
  if (n == 1) return byte(0);
  std::uint32_t c = byte(0) & (0x7Fu >> n);
  for (std::size_t k = 1; k < n; ++k) c = (c << 6) | (byte(k) & 0x3Fu);
  return c;
}

bool is_control_character(std::uint32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x2028 || c == 0x2029 ||
         (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0x200E ||
         c == 0x200F || c == 0x061C;
}

bool is_noncharacter(std::uint32_t c) {
  return (c >= 0xFDD0 && c <= 0xFDEF) || ((c & 0xFFFE) == 0xFFFE && c <= 0x10FFFF);
}

namespace {

constexpr char kHex[] = "0123456789abcdef";

void append_hex_escape(std::string& out, unsigned char c) {
  out += "\\x";
  out += kHex[c >> 4];
  out += kHex[c & 15];
}

void append_code_point_escape(std::string& out, std::uint32_t c) {
  char code[16];
  std::snprintf(code, sizeof code, "\\u%04X", static_cast<unsigned>(c));
  out += code;
}

}  // namespace

std::string printable(std::string_view value, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < value.size();) {
    if (chars++ == max_chars) {
      out += "…";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(value[i]);
    const std::size_t n = utf8_sequence_length(value, i);
    const std::uint32_t code = n == 0 ? 0 : utf8_code_point(value, i, n);
    if (n == 0) {  // not UTF-8: shown as the byte
      append_hex_escape(out, c);
      ++i;
      continue;
    }
    if (n == 1 && (c < 0x20 || c == 0x7F)) {
      if (c == '\n')
        out += "\\n";
      else if (c == '\r')
        out += "\\r";
      else if (c == '\t')
        out += "\\t";
      else
        append_hex_escape(out, c);
    } else if (n == 2 && code <= 0x9F) {
      append_hex_escape(out, c);  // a C1 control character (U+0080 to U+009F), e.g. CSI
      append_hex_escape(out, static_cast<unsigned char>(value[i + 1]));
    } else if (is_control_character(code) || is_noncharacter(code)) {
      append_code_point_escape(out, code);
    } else {
      out.append(value.substr(i, n));
    }
    i += n;
  }
  return out;
}

namespace {

// The bytes of the unit at s[i] of printable()'s output: one of its escapes (\n, \x1b, \u202E),
// whose characters are ASCII, or one code point.
std::size_t unit_bytes(std::string_view s, std::size_t i) {
  if (s[i] != '\\') return std::max<std::size_t>(1, utf8_sequence_length(s, i));
  const char kind = i + 1 < s.size() ? s[i + 1] : '\0';
  const std::size_t longest = kind == 'x' ? 4 : kind == 'u' ? 8 : 2;
  std::size_t n = 1;
  while (n < longest && i + n < s.size() && std::isalnum(static_cast<unsigned char>(s[i + n]))) ++n;
  return n;
}

}  // namespace

std::string printable_capped(std::string_view text, std::size_t max_chars) {
  std::string out = printable(text, std::string::npos);
  std::size_t chars = 0, keep = 0;  // keep: the bytes of the units that fit before the "…"
  for (std::size_t i = 0; i < out.size();) {
    const std::size_t n = unit_bytes(out, i);
    chars += out[i] == '\\' ? n : 1;
    if (chars > max_chars) {
      out.resize(keep);
      out += "…";
      return out;
    }
    if (chars < max_chars) keep = i + n;
    i += n;
  }
  return out;
}

}  // namespace ndr
