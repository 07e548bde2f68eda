#pragma once
// Errors in ndrender come in three kinds, handled the same way everywhere:
//
//  1. The user's input is wrong (a scene, a matrix file, an argument, an output path). Throw an
//     ndr::InputError (or ndr::OutputError when the output cannot be written) that says where
//     (file:line:col, or file plus JSON path) and what was expected. main() prints it as one line
//     and exits with the error's code. Library code never prints and never exits.
//  2. An expected "no result" (a vertex behind an eye, a frame already rendered) is a return
//     value: std::optional, or an empty container.
//  3. Programmer invariants are NDR_DCHECK: checked in debug builds, free in release builds.

#include <cassert>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ndr {

// Process exit codes. Documented in the README; tests match them.
enum class ExitCode : int {
  kOk = 0,
  kDifferent = 1,     // `compare`: some frame differs from its reference
  kBadInput = 2,      // an input (scene, matrix, Gaussian, argument) is wrong or missing
  kOutputFailed = 3,  // an output could not be written, or an external tool failed
  kInternal = 4,      // a bug: an exception that is none of the above
};

// The longest file name or JSON pointer a message quotes, in code points (then "…").
inline constexpr std::size_t kMaxQuotedPathChars = 240;

// Where in an input a problem is. Any part may be empty; to_string() prints what is known, in the
// order compilers use: "file:line:col", "file: /json/path" or "file" (each quoted with
// printable(), cut after kMaxQuotedPathChars).
struct SourceLocation {
  std::string file;
  int line = 0;           // 1-based; 0 = unknown
  int column = 0;         // 1-based; 0 = unknown
  std::string json_path;  // RFC 6901 pointer, e.g. "/objects/0/keys/1/pose"

  std::string to_string() const;
};

// Base of every error that reaches the user. what() is the complete one-line message.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// Kind 1: a bad input. The location and the message are kept apart: what() is
// "<where>: <message>", message() the bare "<what is wrong>; expected <what>", so an error found
// without a place (in math code, say) is moved to one with relocated(), not by editing its text.
class InputError : public Error {
 public:
  InputError(const SourceLocation& where, const std::string& message);
  // An error whose place the message names itself ("--at: …").
  explicit InputError(const std::string& message)
      : Error(ExitCode::kBadInput, message), message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  // The same message at another place.
  InputError relocated(const SourceLocation& where) const { return InputError(where, message_); }

 private:
  SourceLocation where_;
  std::string message_;
};

// An output that cannot be written (bad path, unwritable folder, encoder failure, a failed or
// missing external tool). As for InputError, the parts are kept apart: what() is
// "<path>: <message>", path() the file (or the option, "--video") and message() the rest.
class OutputError : public Error {
 public:
  OutputError(const std::string& path, const std::string& message)
      : Error(ExitCode::kOutputFailed, path + ": " + message), path_(path), message_(message) {}
  // An error whose place the message names itself ("the image I/O module … is missing: …").
  explicit OutputError(const std::string& message)
      : Error(ExitCode::kOutputFailed, message), message_(message) {}
  const std::string& path() const { return path_; }  // "" when the message names the place
  const std::string& message() const { return message_; }

 private:
  std::string path_;
  std::string message_;
};

// An echoed value (a key, a string from a scene, a file name) as it goes into a message:
// control characters escaped (\n, \t, \x1b, C1 as its bytes \xc2\x9b, the others of
// is_control_character() and the noncharacters as \u202E), bytes that are not UTF-8 as \xff, so
// a value can neither start a second line, nor reach the terminal as an escape sequence, nor
// reorder the text after it; cut after `max_chars` code points with "…".
std::string printable(std::string_view value, std::size_t max_chars = 80);

// The longest message line (head, text and all, in code points, without the newline): a message
// never grows with its input, whatever values it quotes.
inline constexpr std::size_t kMaxMessageChars = 996;
// `text` made printable (uncut), then cut to at most `max_chars` code points, the last of them
// "…" when it was cut (never inside an escape such as \x1b).
std::string printable_capped(std::string_view text, std::size_t max_chars);

// The length of the well-formed UTF-8 sequence at text[i] (1 to 4), or 0 if it is not one
// (overlong forms and surrogates are not).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i);
// The code point of the well-formed sequence of n = utf8_sequence_length(text, i) bytes at i.
std::uint32_t utf8_code_point(std::string_view text, std::size_t i, std::size_t n);
// Characters that change how what follows them is shown: C0, DEL, C1, the line and paragraph
// separators (U+2028, U+2029), and the bidirectional marks, embeddings, overrides and isolates
// (U+061C, U+200E, U+200F, U+202A … U+202E, U+2066 … U+2069).
bool is_control_character(std::uint32_t c);
// The 66 noncharacters: U+FDD0 … U+FDEF and the last two code points of every plane
// (U+FFFE, U+FFFF, U+1FFFE, …, U+10FFFF). Not for interchange; cairo refuses them as text.
bool is_noncharacter(std::uint32_t c);

}  // namespace ndr

// Kind 3: programmer invariants.
#define NDR_DCHECK(cond) assert(cond)
