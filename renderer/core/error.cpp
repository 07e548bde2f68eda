#include <ndrender/core/error.h>

namespace ndr {

std::string SourceLocation::to_string() const {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on `s += ":" + x`.
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  if (!json_path.empty()) s.append(": ").append(json_path);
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

namespace {

void append_hex_escape(std::string& out, unsigned char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += "\\x";
  out += kHex[c >> 4];
  out += kHex[c & 15];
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
    if (n == 0) {  // not UTF-8: shown as the byte
      append_hex_escape(out, c);
      ++i;
    } else if (n == 1 && (c < 0x20 || c == 0x7F)) {
      if (c == '\n')
        out += "\\n";
      else if (c == '\r')
        out += "\\r";
      else if (c == '\t')
        out += "\\t";
      else
        append_hex_escape(out, c);
      ++i;
    } else if (n == 2 && c == 0xC2 && static_cast<unsigned char>(value[i + 1]) < 0xA0) {
      append_hex_escape(out, c);  // a C1 control character (U+0080 to U+009F), e.g. CSI
      append_hex_escape(out, static_cast<unsigned char>(value[i + 1]));
      i += 2;
    } else {
      out.append(value.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace ndr
