#include <ndrender/core/json_reader.h>
#include <ndrender/core/json_size.h>
#include <ndrender/core/number_text.h>

namespace ndr {
namespace {

// The index after the white space and comments at text[i].
std::size_t after_space(std::string_view text, std::size_t i) {
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
    } else if (text.compare(i, 2, "//") == 0) {
      const std::size_t end = text.find('\n', i);
      i = end == std::string_view::npos ? text.size() : end;
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string_view::npos ? text.size() : end + 2;
    } else {
      break;
    }
  }
  return i;
}

// The index after the string whose opening quote is at text[i].
std::size_t after_string(std::string_view text, std::size_t i) {
  for (++i; i < text.size(); ++i) {
    if (text[i] == '\\')
      ++i;
    else if (text[i] == '"')
      return i + 1;
  }
  return text.size();
}

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

}  // namespace

JsonSize json_size(std::string_view text) {
  JsonSize size;
  for (std::size_t i = after_space(text, 0); i < text.size(); i = after_space(text, i)) {
    const char c = text[i];
    if (c == '"') {
      i = after_string(text, i);
      const std::size_t next = after_space(text, i);
      if (next < text.size() && text[next] == ':') {
        i = next + 1;  // a key
      } else {
        ++size.values;
        ++size.strings;
      }
    } else if (c == '{' || c == '[') {
      ++size.values;
      ++i;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      ++size.values;
      while (i < text.size() && is_number_char(text[i])) ++i;
    } else if (c >= 'a' && c <= 'z') {
      ++size.values;  // true, false, null (or a syntax error the parser names)
      while (i < text.size() && text[i] >= 'a' && text[i] <= 'z') ++i;
    } else {
      ++i;  // , : ] } and anything else
    }
  }
  return size;
}

double json_tree_bytes(const JsonSize& size) {
  return static_cast<double>(size.values) * kJsonNodeBytes +
         static_cast<double>(size.strings) * static_cast<double>(sizeof(std::string));
}

std::string json_tree_problem(const JsonSize& size) {
  const double bytes = json_tree_bytes(size);
  if (bytes <= kMaxJsonTreeBytes) return {};
  return "the text holds " + format_count(static_cast<double>(size.values)) + " values, about " +
         format_bytes(bytes) + " to read; the limit is about " + format_bytes(kMaxJsonTreeBytes) +
         " (" + number_text(kJsonNodeBytes) + " bytes a value, " +
         std::to_string(sizeof(std::string)) + " more a string); expected a smaller file";
}

}  // namespace ndr
