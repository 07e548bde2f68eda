#pragma once
// Every message ndrender writes to stderr about a run goes through here, so that each is exactly
// one line, "<head>: <text>" (e.g. "ndrender: error: scene.json:3:7: …"): control characters in
// the text are escaped with ndr::printable() (uncut) as a last defence, whatever the code that
// built the text already escaped, so that no value can start a second line or reach the terminal
// as an escape sequence.

#include <string>
#include <string_view>

namespace ndr::cli {

inline constexpr std::string_view kErrorHead = "ndrender: error";
inline constexpr std::string_view kInternalErrorHead = "ndrender: internal error";

// "<head>: <text>\n", the text made printable.
std::string message_line(std::string_view head, std::string_view text);
// message_line() on stderr, flushed.
void print_message(std::string_view head, std::string_view text);

}  // namespace ndr::cli
