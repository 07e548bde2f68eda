#include <ndrender/core/json_reader.h>
#include <ndrender/core/json_size.h>
#include <ndrender/core/nearest_name.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <unordered_map>

namespace ndr {

// Recursive descent over the text, one value per call; the depth is checked before each nested
// call, so the recursion is at most kMaxJsonDepth deep. Every loop consumes at least one byte or
// throws, so the parser ends on any text.
class JsonParser {
 public:
  JsonParser(std::string_view text, JsonDocument& document) : text_(text), d_(document) {}

  void run() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // a byte order mark is not a column
    skip_space();
    if (done()) fail(TextPosition{}, "the file is empty; expected a JSON value");
    const JsonSize size = json_size(text_);
    if (const std::string problem = json_tree_problem(size); !problem.empty())
      fail(TextPosition{}, problem);
    d_.nodes_.reserve(size.values);
    d_.children_.reserve(size.values);
    d_.string_values_.reserve(size.strings);
    d_.nodes_.emplace_back();
    value(0, 0);
    skip_space();
    if (!done()) unexpected("the end of the file after the JSON value");
  }

 private:
  using Node = JsonDocument::Node;
  static_assert(sizeof(Node) + sizeof(std::uint32_t) <= kJsonNodeBytes,
                "kJsonNodeBytes counts a Node and its index in children_");

  bool done() const { return i_ >= text_.size(); }
  char peek() const { return done() ? '\0' : text_[i_]; }
  bool at(std::string_view s) const { return text_.substr(i_, s.size()) == s; }
  void advance() {
    const unsigned char c = static_cast<unsigned char>(text_[i_++]);
    if (c == '\n') {
      ++position_.line;
      position_.column = 1;
    } else if ((c & 0xC0) != 0x80) {  // UTF-8 continuation bytes do not start a column
      ++position_.column;
    }
  }

  [[noreturn]] void fail(TextPosition p, const std::string& message) const {
    throw InputError(SourceLocation{d_.file_, p.line, p.column, {}}, message);
  }
  // What is at the current position, for "syntax error: found …".
  std::string found() const {
    if (done()) return "the end of the file";
    const char c = peek();
    if (c == '"') return "a string";
    if (c == '-' || (c >= '0' && c <= '9')) return "a number";
    std::size_t n = 1;
    while (i_ + n < text_.size() && (static_cast<unsigned char>(text_[i_ + n]) & 0xC0) == 0x80) ++n;
    return "'" + printable(text_.substr(i_, n)) + "'";
  }
  [[noreturn]] void unexpected(const std::string& expected) const {
    fail(position_, "syntax error: found " + found() + "; expected " + expected);
  }

  // White space and the comments `// …` (to the end of the line) and `/* … */`.
  void skip_space() {
    while (!done()) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        advance();
      } else if (at("//")) {
        while (!done() && peek() != '\n') advance();
      } else if (at("/*")) {
        const TextPosition start = position_;
        advance();
        advance();
        while (!done() && !at("*/")) advance();
        if (done()) fail(start, "syntax error: this comment has no end; expected '*/'");
        advance();
        advance();
      } else {
        return;
      }
    }
  }

  void value(std::uint32_t id, int depth) {
    d_.nodes_[id].at = position_;
    const char c = peek();
    if (c == '{' || c == '[') {
      if (depth >= kMaxJsonDepth)
        fail(position_, "the arrays and objects nest deeper than " + std::to_string(kMaxJsonDepth) +
                            " levels here; expected at most " + std::to_string(kMaxJsonDepth));
      if (c == '{')
        object(id, depth + 1);
      else
        array(id, depth + 1);
    } else if (c == '"') {
      std::string s = string();
      d_.nodes_[id].type = JsonType::kString;
      d_.nodes_[id].first = static_cast<std::uint32_t>(d_.string_values_.size());
      d_.string_values_.push_back(std::move(s));
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      number(id);
    } else if (at("true") || at("false") || at("null")) {
      Node& n = d_.nodes_[id];
      n.type = c == 'n' ? JsonType::kNull : JsonType::kBoolean;
      if (c == 't') n.flags |= JsonDocument::kTrue;
      for (std::size_t k = c == 'f' ? 5 : 4; k > 0; --k) advance();
    } else {
      unexpected("a value (an object, array, string, number, true, false or null)");
    }
  }

  // Appends the children collected for one container to the document, contiguously.
  void close(std::uint32_t id, const std::vector<std::uint32_t>& children) {
    Node& n = d_.nodes_[id];
    n.first = static_cast<std::uint32_t>(d_.children_.size());
    n.count = static_cast<std::uint32_t>(children.size());
    d_.children_.insert(d_.children_.end(), children.begin(), children.end());
  }
  std::uint32_t add_child(std::uint32_t parent, std::size_t index) {
    const auto id = static_cast<std::uint32_t>(d_.nodes_.size());
    Node& n = d_.nodes_.emplace_back();
    n.parent = parent;
    n.index = static_cast<std::uint32_t>(index);
    n.at = n.key_at = position_;
    return id;
  }
  // After an element or member: ',' and more, or the closing bracket.
  bool next(char close_bracket, const char* expected) {
    skip_space();
    if (peek() == close_bracket) {
      advance();
      return false;
    }
    if (peek() != ',') unexpected(expected);
    const TextPosition comma = position_;
    advance();
    skip_space();
    if (peek() == close_bracket)
      fail(position_, std::string("syntax error: a trailing comma before '") + close_bracket +
                          "' is not allowed (the comma at line " + std::to_string(comma.line) +
                          ", column " + std::to_string(comma.column) + "); expected another " +
                          (close_bracket == '}' ? "member" : "element"));
    return true;
  }

  void array(std::uint32_t id, int depth) {
    d_.nodes_[id].type = JsonType::kArray;
    advance();  // [
    std::vector<std::uint32_t> children;
    skip_space();
    if (peek() == ']') {
      advance();
    } else {
      do {
        const std::uint32_t child = add_child(id, children.size());
        children.push_back(child);
        value(child, depth);
      } while (next(']', "',' or ']' after an array element"));
    }
    close(id, children);
  }

  void object(std::uint32_t id, int depth) {
    d_.nodes_[id].type = JsonType::kObject;
    advance();  // {
    std::vector<std::uint32_t> children;
    std::unordered_map<std::string, TextPosition> seen;
    skip_space();
    if (peek() == '}') {
      advance();
    } else {
      do {
        if (peek() != '"') unexpected("a key in double quotes");
        const std::uint32_t child = add_child(id, children.size());
        children.push_back(child);
        const TextPosition key_at = position_;
        std::string key = string();
        Node& n = d_.nodes_[child];
        n.key = static_cast<std::uint32_t>(d_.strings_.size());
        n.key_size = static_cast<std::uint32_t>(key.size());
        d_.strings_ += key;
        if (const auto it = seen.find(key); it != seen.end())
          throw InputError(d_.location(child, key_at),
                           JsonValue(&d_, child).name() + " is given twice (first at line " +
                               std::to_string(it->second.line) + ", column " +
                               std::to_string(it->second.column) + "); expected each key once");
        seen.emplace(std::move(key), key_at);
        skip_space();
        if (peek() != ':') unexpected("':' after the key");
        advance();
        skip_space();
        value(child, depth);
      } while (next('}', "',' or '}' after an object member"));
    }
    close(id, children);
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
  // The four hex digits after "\u".
  std::uint32_t hex4() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = peek();
      const int digit = c >= '0' && c <= '9'   ? c - '0'
                        : c >= 'a' && c <= 'f' ? c - 'a' + 10
                        : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                               : -1;
      if (digit < 0 || done()) unexpected("four hexadecimal digits after \\u");
      v = v * 16 + static_cast<std::uint32_t>(digit);
      advance();
    }
    return v;
  }
  std::uint32_t unicode_escape(TextPosition start) {
    std::uint32_t cp = hex4();
    if (cp >= 0xDC00 && cp < 0xE000)
      fail(start, "syntax error: a lone low surrogate \\u" + std::string(number_hex(cp)) +
                      "; expected a high surrogate before it");
    if (cp >= 0xD800 && cp < 0xDC00) {  // a UTF-16 pair encodes one code point above U+FFFF
      if (!at("\\u"))
        fail(start,
             "syntax error: a high surrogate without its low surrogate; expected \\uDC00 … \\uDFFF "
             "after it");
      advance();
      advance();
      const std::uint32_t low = hex4();
      if (low < 0xDC00 || low >= 0xE000)
        fail(start,
             "syntax error: a high surrogate without its low surrogate; expected \\uDC00 … \\uDFFF "
             "after it");
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    }
    return cp;
  }
  static std::string number_hex(std::uint32_t cp) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string s;
    for (int shift = 12; shift >= 0; shift -= 4) s += kHex[(cp >> shift) & 15];
    return s;
  }
  void escape(std::string& out) {
    const TextPosition start = position_;
    advance();  // backslash
    const char e = peek();
    static constexpr std::string_view kFrom = "\"\\/bfnrt", kTo = "\"\\/\b\f\n\r\t";
    if (const std::size_t k = kFrom.find(e); !done() && k != std::string_view::npos) {
      out += kTo[k];
      advance();
    } else if (e == 'u' && !done()) {
      advance();
      append_utf8(out, unicode_escape(start));
    } else {
      unexpected("an escape: \\\", \\\\, \\/, \\b, \\f, \\n, \\r, \\t or \\uXXXX");
    }
  }
  // A string at its opening quote; returns its decoded contents.
  std::string string() {
    const TextPosition start = position_;
    std::string out;
    advance();  // "
    while (true) {
      if (done()) fail(start, "syntax error: this string has no closing quote; expected '\"'");
      const unsigned char c = static_cast<unsigned char>(peek());
      if (c == '"') break;
      if (c == '\\') {
        escape(out);
      } else if (c < 0x20) {
        fail(position_, "syntax error: the control character " + printable(text_.substr(i_, 1)) +
                            " is inside a string; expected it escaped (\\n, \\t, \\u0000, …)");
      } else {
        const std::size_t n = utf8_sequence_length(text_, i_);
        if (n == 0)
          fail(position_,
               "syntax error: a byte that is not UTF-8 inside a string; expected UTF-8 text");
        out.append(text_.substr(i_, n));
        for (std::size_t k = 0; k < n; ++k) advance();
      }
    }
    advance();  // "
    if (out.find('\0') != std::string::npos)
      fail(start, "the string \"" + printable(out) +
                      "\" holds a NUL character (\\u0000); expected text without NUL");
    return out;
  }

  void digits() {
    if (!(peek() >= '0' && peek() <= '9')) unexpected("a digit");
    while (peek() >= '0' && peek() <= '9' && !done()) advance();
  }
  // -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
  void number(std::uint32_t id) {
    const std::size_t begin = i_;
    const TextPosition start = position_;
    if (peek() == '-') advance();
    if (peek() == '0')
      advance();
    else
      digits();
    bool whole = true;
    if (peek() == '.' && !done()) {
      whole = false;
      advance();
      digits();
    }
    if ((peek() == 'e' || peek() == 'E') && !done()) {
      whole = false;
      advance();
      if (peek() == '+' || peek() == '-') advance();
      digits();
    }
    const std::string_view token = text_.substr(begin, i_ - begin);
    Node& n = d_.nodes_[id];
    n.type = JsonType::kNumber;
    n.first = static_cast<std::uint32_t>(begin);
    n.count = static_cast<std::uint32_t>(token.size());
    if (whole) {
      long long integer = 0;
      const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), integer);
      if (ec == std::errc() && end == token.data() + token.size()) n.flags |= JsonDocument::kWhole;
    }
    double number = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), number);
    if (ec == std::errc::result_out_of_range && overflows(token))
      fail(start, "the number " + printable(token) +
                      " is too large for a double; expected a magnitude below 1.8e308");
  }
  // Whether a number that from_chars found out of range is too large (and not too small): its
  // decimal exponent, counted from its first significant digit, is positive.
  static bool overflows(std::string_view token) {
    long long exponent = 0;
    const std::size_t e = token.find_first_of("eE");
    if (e != std::string_view::npos) {
      std::string_view digits = token.substr(e + 1);
      const bool negative = !digits.empty() && digits[0] == '-';
      if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) digits.remove_prefix(1);
      if (std::from_chars(digits.data(), digits.data() + digits.size(), exponent).ec != std::errc())
        return !negative;  // beyond long long: the sign decides
      if (negative) exponent = -exponent;
    }
    const std::string_view mantissa = token.substr(0, e);
    const std::size_t point = std::min(mantissa.find('.'), mantissa.size());
    const std::size_t first = mantissa.find_first_of("123456789");
    if (first == std::string_view::npos) return false;
    const long long place = first < point ? static_cast<long long>(point - first)
                                          : -static_cast<long long>(first - point) + 1;
    return exponent + place > 0;
  }

  std::string_view text_;
  JsonDocument& d_;
  std::size_t i_ = 0;
  TextPosition position_;
};

// ---- JsonValue ---------------------------------------------------------------------------------

const JsonDocument::Node& JsonValue::checked(JsonType type) const {
  const JsonDocument::Node& n = document_->node(node_);
  NDR_DCHECK(n.type == type);
  (void)type;
  return n;
}

JsonType JsonValue::type() const { return document_->node(node_).type; }
bool JsonValue::boolean() const {
  return (checked(JsonType::kBoolean).flags & JsonDocument::kTrue) != 0;
}
double JsonValue::number() const {
  // Read again from the text (the parser has checked it): a double per value would cost 8 bytes
  // of every value of the tree.
  const std::string_view token = number_text();
  double x = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
  return ec == std::errc() ? x : 0.0;  // out of range here is underflow: zero
}
std::optional<long long> JsonValue::whole() const {
  const auto& n = checked(JsonType::kNumber);
  if (n.flags & JsonDocument::kWhole) {
    const std::string_view token = number_text();
    long long integer = 0;
    std::from_chars(token.data(), token.data() + token.size(), integer);
    return integer;
  }
  // 60.0 or 6e1 is a whole number written as a float: JSON does not tell them apart.
  const double x = number();
  if (x == std::floor(x) && std::abs(x) < 9e15) return static_cast<long long>(x);
  return std::nullopt;
}
std::string_view JsonValue::number_text() const {
  const auto& n = checked(JsonType::kNumber);
  return std::string_view(*document_->text_).substr(n.first, n.count);
}
const std::string& JsonValue::string() const {
  return document_->string_values_[checked(JsonType::kString).first];
}
std::size_t JsonValue::size() const {
  const auto& n = document_->node(node_);
  return n.type == JsonType::kArray || n.type == JsonType::kObject ? n.count : 0;
}
JsonValue JsonValue::operator[](std::size_t i) const {
  const auto& n = document_->node(node_);
  NDR_DCHECK((n.type == JsonType::kArray || n.type == JsonType::kObject) && i < n.count);
  return JsonValue(document_, document_->children_[n.first + i]);
}
std::string_view JsonValue::key() const {
  const auto& n = document_->node(node_);
  if (n.parent == JsonDocument::kNone || document_->node(n.parent).type != JsonType::kObject)
    return {};
  return document_->key_of(n);
}

std::optional<JsonValue> JsonValue::member(std::string_view key) const {
  const auto& n = checked(JsonType::kObject);
  auto& asked = document_->use(node_).asked;
  if (std::find(asked.begin(), asked.end(), key) == asked.end()) asked.emplace_back(key);
  for (std::uint32_t k = 0; k < n.count; ++k) {
    const std::uint32_t child = document_->children_[n.first + k];
    if (document_->key_of(document_->node(child)) == key) {
      document_->node(child).marks |= JsonDocument::kRead;
      return JsonValue(document_, child);
    }
  }
  return std::nullopt;
}

std::string JsonValue::pointer() const {
  std::vector<std::string> tokens;
  for (std::uint32_t i = node_; document_->node(i).parent != JsonDocument::kNone;
       i = document_->node(i).parent) {
    const auto& n = document_->node(i);
    tokens.push_back(document_->node(n.parent).type == JsonType::kArray
                         ? std::to_string(n.index)
                         : JsonDocument::escape(document_->key_of(n)));
  }
  std::string p;
  for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) p.append("/").append(*it);
  return p;
}
SourceLocation JsonValue::where() const {
  return document_->location(node_, document_->node(node_).at);
}
TextPosition JsonValue::position() const { return document_->node(node_).at; }
SourceLocation JsonValue::key_where() const {
  return document_->location(node_, document_->node(node_).key_at);
}

std::string JsonValue::name() const {
  std::string suffix;
  for (std::uint32_t i = node_; document_->node(i).parent != JsonDocument::kNone;
       i = document_->node(i).parent) {
    const auto& n = document_->node(i);
    if (document_->node(n.parent).type == JsonType::kObject)
      return "\"" + printable(document_->key_of(n)) + "\"" + suffix;
    suffix = "[" + std::to_string(n.index) + "]" + suffix;
  }
  return suffix.empty() ? document_->root_name_ : "item " + suffix;
}

std::string JsonValue::description() const {
  switch (type()) {
    case JsonType::kNull:
      return "null";
    case JsonType::kBoolean:
      return boolean() ? "true" : "false";
    case JsonType::kString:
      return "the string \"" + printable(string()) + "\"";
    case JsonType::kNumber:
      return "the number " + printable(number_text());
    case JsonType::kArray:
      return "an array of " + std::to_string(size());
    case JsonType::kObject:
      return "an object";
  }
  return "a value";
}

void JsonValue::fail(const std::string& message) const { throw InputError(where(), message); }
void JsonValue::wrong_type(const std::string& expected) const {
  fail(name() + " is " + description() + "; expected " + expected);
}

double JsonValue::as_number(const std::string& expected) const {
  if (!is_number()) wrong_type(expected);
  return number();
}
long long JsonValue::as_integer(const std::string& expected) const {
  if (!is_number()) wrong_type(expected);
  if (const auto w = whole()) return *w;
  if (std::abs(number()) >= 9e15)
    fail(name() + " is " + printable(number_text()) + ", too large; expected " + expected);
  fail(name() + " is " + printable(number_text()) + ", not a whole number; expected " + expected);
}
const std::string& JsonValue::as_string(const std::string& expected) const {
  if (!is_string()) wrong_type(expected);
  return string();
}
std::size_t JsonValue::as_array(const std::string& expected) const {
  if (!is_array()) wrong_type(expected);
  return size();
}
const JsonValue& JsonValue::as_object(const std::string& section,
                                      const std::string& expected) const {
  if (!is_object()) wrong_type(expected);
  document_->use(node_).section = section;
  return *this;
}

// ---- JsonDocument ------------------------------------------------------------------------------

JsonDocument JsonDocument::parse(std::string_view text, std::string file, std::string root_name) {
  NDR_DCHECK(text.size() < 0xFFFFFFFFu);
  JsonDocument d;
  d.file_ = std::move(file);
  d.root_name_ = std::move(root_name);
  d.text_ = std::make_unique<const std::string>(text);
  JsonParser(*d.text_, d).run();
  return d;
}

JsonDocument JsonDocument::read_file(const std::filesystem::path& path, const std::string& what,
                                     std::string root_name, const SourceLocation& where) {
  const std::string text = read_input_file(path, what, where, kMaxSceneFileBytes);
  return parse(text, path.string(), std::move(root_name));
}

JsonValue JsonDocument::root() const { return JsonValue(this, 0); }

SourceLocation JsonDocument::location(std::uint32_t i, TextPosition p) const {
  return {file_, p.line, p.column, JsonValue(this, i).pointer()};
}

JsonDocument::ObjectUse& JsonDocument::use(std::uint32_t object) const {
  auto [it, added] = uses_.try_emplace(object);
  if (added) it->second.section = "object";
  return it->second;
}

SourceLocation JsonDocument::locate(const std::string& pointer) const {
  std::uint32_t id = 0;
  std::size_t from = pointer.empty() ? std::string::npos : 1;
  while (from != std::string::npos && from <= pointer.size()) {
    const std::size_t slash = pointer.find('/', from);
    const std::string token =
        pointer.substr(from, slash == std::string::npos ? std::string::npos : slash - from);
    const Node& n = nodes_[id];
    if (n.type != JsonType::kArray && n.type != JsonType::kObject) break;  // count is text's
    std::optional<std::uint32_t> child;
    for (std::uint32_t k = 0; k < n.count && !child; ++k) {
      const std::uint32_t c = children_[n.first + k];
      const bool match = n.type == JsonType::kArray ? std::to_string(k) == token
                                                    : escape(key_of(nodes_[c])) == token;
      if (match) child = c;
    }
    if (!child) break;
    id = *child;
    from = slash == std::string::npos ? std::string::npos : slash + 1;
  }
  return location(id, nodes_[id].at);
}

void JsonDocument::report_unused() const {
  // The nodes are in the order of the text, each after its parent: a value is within a stopped
  // one when it or its parent is, found in one pass.
  std::vector<bool> stopped(nodes_.size(), false);
  InputErrorList all = errors_;
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    stopped[i] = (n.marks & kStopped) || (n.parent != kNone && stopped[n.parent]);
    if (n.parent == kNone || (n.marks & kRead) || nodes_[n.parent].type != JsonType::kObject ||
        stopped[n.parent])
      continue;
    const auto use = uses_.find(n.parent);
    if (use == uses_.end()) continue;  // an object no reader looked into
    const std::string key(key_of(n));
    const auto& known = use->second.asked;
    // The suggestion costs |key|·|known name| steps: not worth it, nor readable, for long keys.
    const auto suggestion =
        key.size() <= 64 ? nearest_name(key, known) : std::optional<std::string>{};
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    const std::string& section = use->second.section;
    all.add(InputError(location(i, n.key_at),
                       "unknown key \"" + printable(key) + "\" " +
                           (section == "scene" ? "at the top level" : "in the " + section) +
                           (suggestion ? " (did you mean \"" + *suggestion + "\"?)" : "") +
                           "; expected " + (known.empty() ? "no keys" : "one of " + list)));
  }
  all.throw_if_any();
}

void JsonDocument::record_error(const JsonValue& stopped) const {
  NDR_DCHECK(stopped.document_ == this);
  nodes_[stopped.node_].marks |= kStopped;
  errors_.add_current();
}

void JsonDocument::record_error() const { errors_.add_current(); }

double JsonDocument::memory_bytes() const {
  double strings = static_cast<double>(strings_.capacity());
  for (const std::string& s : string_values_)
    strings += sizeof(std::string) + (s.size() > 15 ? s.capacity() + 1 : 0);
  return static_cast<double>(text_ ? text_->capacity() : 0) +
         static_cast<double>(nodes_.capacity() * sizeof(Node)) +
         static_cast<double>(children_.capacity() * sizeof(std::uint32_t)) + strings;
}

std::map<std::string, std::vector<std::string>> JsonDocument::keys_asked() const {
  std::map<std::string, std::vector<std::string>> sections;
  for (const auto& [node, use] : uses_) {
    auto& keys = sections[use.section];
    for (const std::string& k : use.asked)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  return sections;
}

std::string JsonDocument::escape(std::string_view token) {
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

std::string JsonDocument::value_name(const std::string& pointer) {
  std::string suffix;
  std::string rest = pointer;
  while (!rest.empty()) {
    const std::size_t slash = rest.rfind('/');
    const std::string token = rest.substr(slash + 1);
    rest.resize(slash == std::string::npos ? 0 : slash);
    if (!token.empty() && token.find_first_not_of("0123456789") == std::string::npos) {
      suffix = "[" + token + "]" + suffix;
      continue;
    }
    std::string key;
    for (std::size_t i = 0; i < token.size(); ++i) {  // undo RFC 6901 escaping
      if (token[i] == '~' && i + 1 < token.size())
        key += token[++i] == '0' ? '~' : '/';
      else
        key += token[i];
    }
    return "\"" + printable(key) + "\"" + suffix;
  }
  return suffix.empty() ? "the value" : "item " + suffix;
}

}  // namespace ndr
