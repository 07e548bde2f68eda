#include "scene/json_source_map.h"

#include <cstdint>

namespace ndr {
namespace {

class Scanner {
 public:
  Scanner(std::string_view text, std::unordered_map<std::string, JsonSourceMap::Entry>& entries,
          std::vector<JsonSourceMap::DuplicateKey>& duplicates)
      : text_(text), entries_(entries), duplicates_(duplicates) {}

  void run() {
    // A UTF-8 byte order mark, which nlohmann skips too, is not a column.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;
    skip_space();
    const TextPosition start = position_;
    value("", start);
  }

 private:
  bool done() const { return i_ >= text_.size(); }
  char peek() const { return done() ? '\0' : text_[i_]; }
  void advance() {
    const unsigned char c = static_cast<unsigned char>(text_[i_++]);
    if (c == '\n') {
      ++position_.line;
      position_.column = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++position_.column;
    }
  }
  // The whitespace and comments that nlohmann's ignore_comments skips.
  void skip_space() {
    while (!done()) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        advance();
      } else if (c == '/' && i_ + 1 < text_.size() && text_[i_ + 1] == '/') {
        while (!done() && peek() != '\n') advance();
      } else if (c == '/' && i_ + 1 < text_.size() && text_[i_ + 1] == '*') {
        advance();
        advance();
        while (!done() && !(peek() == '*' && i_ + 1 < text_.size() && text_[i_ + 1] == '/'))
          advance();
        if (!done()) {
          advance();
          advance();
        }
      } else {
        return;
      }
    }
  }
  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  std::uint32_t hex4() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4 && !done(); ++k) {
      const char c = peek();
      v = v * 16 + static_cast<std::uint32_t>(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
      advance();
    }
    return v;
  }
  // A string starting at its opening quote; returns the decoded contents.
  std::string string() {
    std::string out;
    advance();  // "
    while (!done() && peek() != '"') {
      if (peek() == '\\') {
        advance();
        const char e = peek();
        advance();
        switch (e) {
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'n':
            out += '\n';
            break;
          case 'r':
            out += '\r';
            break;
          case 't':
            out += '\t';
            break;
          case 'u': {
            std::uint32_t cp = hex4();
            // A UTF-16 surrogate pair encodes one code point above U+FFFF.
            if (cp >= 0xD800 && cp < 0xDC00 && peek() == '\\') {
              advance();
              advance();  // u
              const std::uint32_t low = hex4();
              cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            }
            append_utf8(out, cp);
            break;
          }
          default:
            out += e;  // " \ /
        }
      } else {
        out += peek();
        advance();
      }
    }
    if (!done()) advance();  // "
    return out;
  }
  void value(const std::string& pointer, TextPosition key) {
    entries_[pointer] = {position_, key};
    const char c = peek();
    if (c == '{') {
      advance();
      std::unordered_map<std::string, TextPosition> seen;
      skip_space();
      while (!done() && peek() != '}') {
        const TextPosition key_at = position_;
        const std::string name = string();
        const std::string child = pointer + "/" + JsonSourceMap::escape(name);
        if (const auto it = seen.find(name); it != seen.end())
          duplicates_.push_back({child, it->second, key_at});
        else
          seen.emplace(name, key_at);
        skip_space();
        if (peek() == ':') advance();
        skip_space();
        value(child, key_at);
        skip_space();
        if (peek() == ',') advance();
        skip_space();
      }
      if (!done()) advance();
    } else if (c == '[') {
      advance();
      skip_space();
      int index = 0;
      while (!done() && peek() != ']') {
        value(pointer + "/" + std::to_string(index++), position_);
        skip_space();
        if (peek() == ',') advance();
        skip_space();
      }
      if (!done()) advance();
    } else if (c == '"') {
      string();
    } else {
      // number, true, false, null: up to the next delimiter
      while (!done()) {
        const char d = peek();
        if (d == ',' || d == '}' || d == ']' || d == ' ' || d == '\t' || d == '\n' || d == '\r' ||
            d == '/')
          break;
        advance();
      }
    }
  }

  std::string_view text_;
  std::size_t i_ = 0;
  TextPosition position_;
  std::unordered_map<std::string, JsonSourceMap::Entry>& entries_;
  std::vector<JsonSourceMap::DuplicateKey>& duplicates_;
};

}  // namespace

JsonSourceMap JsonSourceMap::scan(std::string_view text) {
  JsonSourceMap map;
  Scanner(text, map.entries_, map.duplicates_).run();
  return map;
}

JsonSourceMap::Entry JsonSourceMap::find(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    if (const auto it = entries_.find(p); it != entries_.end()) return it->second;
    if (p.empty()) return {};
    p.resize(p.rfind('/'));
  }
}

std::string JsonSourceMap::escape(std::string_view token) {
  std::string out;
  for (const char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string JsonSourceMap::value_name(const std::string& pointer) {
  std::string suffix;
  std::string rest = pointer;
  while (!rest.empty()) {
    const std::size_t slash = rest.rfind('/');
    const std::string token = rest.substr(slash + 1);
    rest.resize(slash);
    if (!token.empty() && token.find_first_not_of("0123456789") == std::string::npos) {
      suffix = "[" + token + "]" + suffix;
      continue;
    }
    std::string key;
    for (std::size_t i = 0; i < token.size(); ++i) {  // undo RFC 6901 escaping
      if (token[i] == '~' && i + 1 < token.size()) {
        key += token[++i] == '0' ? '~' : '/';
      } else {
        key += token[i];
      }
    }
    return "\"" + key + "\"" + suffix;
  }
  return suffix.empty() ? "the scene" : "item " + suffix;
}

}  // namespace ndr
