#pragma once
// JsonDocument and JsonValue: the one reader of every JSON input (scenes, Gaussian files,
// rotation keys, and any later one). It parses JSON with comments (`//` and `/* */`) itself, in
// one pass, into a tree of values that know where they are: every later error (a wrong type, a
// value out of range, an unknown key) points at file:line:col (columns count UTF-8 code points,
// core/input_file.h) and the JSON pointer (RFC 6901), and reads "X is Y; expected Z".
//
// Rules every JSON input obeys, checked while parsing (InputError at the place, exit 2):
//  - RFC 8259 plus comments; a UTF-8 byte order mark at the start is skipped; strings are UTF-8;
//  - at most kMaxJsonDepth nested arrays and objects, so no input can exhaust the stack;
//  - every number within the range of a double (1e309 is an error, not infinity; 1e-400 is 0);
//  - no key twice in one object;
//  - no NUL in a string (written \u0000): names and paths cannot hold one.
//
// Memory: the document keeps a copy of the text (numbers are read from it when asked for, not
// stored), and per value one Node of kJsonNodeBytes, its place among its parent's children, and
// for strings the decoded string. The values are counted before any Node is made
// (core/json_size.h), so the tree is allocated once, at its size, and a text whose tree would
// need more than kMaxJsonTreeBytes is refused before it is built: at most 48 bytes a value, and
// a value takes at least two bytes of text ("1,"), so the tree is a bounded multiple of the text.
//
// Unknown keys are found as pbrt finds unused parameters (ReportUnused): a reader asks each
// object for the keys it knows (member()), and report_unused() names every key nobody asked
// for, suggesting the nearest key that was asked for.
//
// All the errors at once: a reader may go on after an error in one value (record_error()), so
// that the text's every error is reported in one pass (core/input_errors.h); report_unused()
// then throws them all, with the unknown keys, in the order of the text. The objects whose
// reading an error cut short are not searched for unknown keys (their unread keys are not
// unknown).

#include <ndrender/core/error.h>
#include <ndrender/core/input_errors.h>
#include <ndrender/core/input_file.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ndr {

inline constexpr int kMaxJsonDepth = 64;
// The bytes a value costs in the tree (a Node and its index among its parent's children), and
// the largest tree read.
inline constexpr double kJsonNodeBytes = 48;
inline constexpr double kMaxJsonTreeBytes = 1.5 * (1u << 30);

class JsonValue;

enum class JsonType : std::uint8_t { kNull, kBoolean, kNumber, kString, kArray, kObject };

class JsonDocument {
 public:
  // Parses `text` (copied). `file` names it in messages; `root_name` is how messages name the
  // whole value ("the scene", "the Gaussian"). Throws InputError at the text's first syntax
  // error, or when its tree would take more than kMaxJsonTreeBytes.
  static JsonDocument parse(std::string_view text, std::string file, std::string root_name);
  // read_input_file(path, what, where), then parse().
  static JsonDocument read_file(const std::filesystem::path& path, const std::string& what,
                                std::string root_name, const SourceLocation& where = {});

  JsonValue root() const;
  const std::string& file() const { return file_; }
  // The location of the value at `pointer`, or of its nearest enclosing value (for errors found
  // by code that knows only the pointer, e.g. check_gaussian's "/cov/1/0").
  SourceLocation locate(const std::string& pointer) const;

  // Records, for every member of an object that was asked for keys whose key no one asked for,
  // "unknown key \"k\" in the style (did you mean …?); expected one of …" at the key; then
  // throws the errors recorded (errors().throw_if_any()): the first in the order of the text, or
  // all of them as an InputErrors.
  void report_unused() const;
  // Records the InputError being handled (call it in a catch block): `stopped` is the value whose
  // reading it stopped, so that objects within it are not searched for unknown keys.
  void record_error(const JsonValue& stopped) const;
  // The same for an error that stopped no value's reading (a key that is missing).
  void record_error() const;
  const InputErrorList& errors() const { return errors_; }
  // The bytes the document holds: the text, the tree and the decoded strings.
  double memory_bytes() const;
  // The keys asked for, by section (see JsonValue::as_object), in the order first asked.
  std::map<std::string, std::vector<std::string>> keys_asked() const;

  // RFC 6901 escaping of one reference token: '~' → "~0", '/' → "~1".
  static std::string escape(std::string_view token);
  // How a message names the value at `pointer` (as JsonValue::name; "" → "the value").
  static std::string value_name(const std::string& pointer);
  // The same for the value at `where` (its json_path).
  static std::string value_name(const SourceLocation& where) { return value_name(where.json_path); }

 private:
  friend class JsonValue;
  friend class JsonParser;
  static constexpr std::uint32_t kNone = 0xFFFFFFFF;
  // kBoolean's value, and a number written without fraction or exponent that fits long long.
  static constexpr std::uint8_t kTrue = 1, kWhole = 2;
  // Set by readers: a member whose key someone asked for; a value whose reading an error stopped.
  static constexpr std::uint8_t kRead = 1, kStopped = 2;
  struct Node {
    JsonType type = JsonType::kNull;
    std::uint8_t flags = 0;          // kTrue, kWhole
    mutable std::uint8_t marks = 0;  // kRead, kStopped
    std::uint32_t parent = kNone;
    std::uint32_t index = 0;  // among the parent's children
    // Containers: the children, children_[first … first + count). Numbers: the text, at byte
    // `first`, `count` bytes. Strings: string_values_[first].
    std::uint32_t first = 0, count = 0;
    std::uint32_t key = 0, key_size = 0;  // a member's key, in strings_
    TextPosition at, key_at;
  };
  struct ObjectUse {
    std::string section;
    std::vector<std::string> asked;
  };

  const Node& node(std::uint32_t i) const { return nodes_[i]; }
  std::string_view key_of(const Node& n) const { return {strings_.data() + n.key, n.key_size}; }
  SourceLocation location(std::uint32_t i, TextPosition p) const;
  ObjectUse& use(std::uint32_t object) const;

  std::string file_;
  std::string root_name_;
  std::unique_ptr<const std::string> text_;  // on the heap: JsonValue's views survive a move
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> children_;
  std::string strings_;  // decoded keys, back to back
  std::vector<std::string> string_values_;
  mutable std::map<std::uint32_t, ObjectUse> uses_;  // by object node
  mutable InputErrorList errors_;
};

// A handle on one value of a JsonDocument (which must outlive it).
class JsonValue {
 public:
  JsonType type() const;
  bool is_null() const { return type() == JsonType::kNull; }
  bool is_boolean() const { return type() == JsonType::kBoolean; }
  bool is_number() const { return type() == JsonType::kNumber; }
  bool is_string() const { return type() == JsonType::kString; }
  bool is_array() const { return type() == JsonType::kArray; }
  bool is_object() const { return type() == JsonType::kObject; }

  // The contents; each requires the matching type.
  bool boolean() const;
  double number() const;                   // finite
  std::optional<long long> whole() const;  // the number, if it is a whole number in long long
  std::string_view number_text() const;    // as written
  const std::string& string() const;
  std::size_t size() const;  // elements of an array, members of an object
  // Element i of an array, or member i of an object (in the order of the text; reading a member
  // this way does not record its key as known, see member()).
  JsonValue operator[](std::size_t i) const;
  // The key of an object's member ("" for an array element or the root).
  std::string_view key() const;

  // Member `key` of an object, if present. Asking records `key` as known in this object, present
  // or not (see JsonDocument::report_unused).
  std::optional<JsonValue> member(std::string_view key) const;

  // Where the value starts, with its JSON pointer; key_where(): where its key starts (the value
  // itself for array elements and the root).
  SourceLocation where() const;
  SourceLocation key_where() const;
  TextPosition position() const;  // where() without the file and the pointer: no allocation
  std::string pointer() const;
  // How a message names the value: its key with the indices below it ("\"rotations\"[0][2]"),
  // or the document's name for the root ("the scene").
  std::string name() const;
  // The value for a message: "the string \"x\"", "the number 5", "an array of 3", "an object", …
  std::string description() const;

  // Checked access, each an InputError "<name> is <description>; expected <expected>" otherwise.
  double as_number(const std::string& expected = "a number") const;
  long long as_integer(const std::string& expected = "an integer") const;  // 60.0 counts
  const std::string& as_string(const std::string& expected = "a string") const;
  std::size_t as_array(const std::string& expected) const;  // returns the size
  // An object whose unknown keys report_unused() names as "in the <section>" ("at the top level"
  // for the section "scene").
  const JsonValue& as_object(const std::string& section, const std::string& expected) const;

  const JsonDocument& document() const { return *document_; }

  [[noreturn]] void fail(const std::string& message) const;  // InputError at where()
  [[noreturn]] void wrong_type(const std::string& expected) const;

 private:
  friend class JsonDocument;
  friend class JsonParser;
  JsonValue(const JsonDocument* document, std::uint32_t node) : document_(document), node_(node) {}
  const JsonDocument::Node& checked(JsonType type) const;  // the node, of that type
  const JsonDocument* document_;
  std::uint32_t node_;
};

}  // namespace ndr
