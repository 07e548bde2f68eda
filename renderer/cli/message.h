#pragma once
// Every message ndrender writes to stderr about a run goes through here, so that each is exactly
// one line, "<head>: <text>" (e.g. "ndrender: error: scene.json:3:7: …"): control characters in
// the text are escaped with ndr::printable() as a last defence, whatever the code that built the
// text already escaped, so that no value can start a second line or reach the terminal as an
// escape sequence, and the line is cut at ndr::kMaxMessageChars code points ("…").
//
// What goes to stdout (summaries, "wrote …", lists of files) is made printable too, uncut: a
// file name in a list is data, and cutting it would name another file.

#include <string>
#include <string_view>

namespace ndr::cli {

inline constexpr std::string_view kErrorHead = "ndrender: error";
inline constexpr std::string_view kInternalErrorHead = "ndrender: internal error";
// A warning never changes the exit code: "<where>: <what>; <what to do>".
inline constexpr std::string_view kWarningHead = "ndrender: warning";
// How a run went that the user may want to know (fewer frames in flight than threads, say).
inline constexpr std::string_view kNoteHead = "ndrender: note";
// A run stopped by SIGINT or SIGTERM: what was written, what to do.
inline constexpr std::string_view kInterruptedHead = "ndrender: interrupted";

// "<head>: <text>\n", the text made printable.
std::string message_line(std::string_view head, std::string_view text);
// message_line() on stderr, flushed.
void print_message(std::string_view head, std::string_view text);
// print_message(kWarningHead, text) and print_message(kNoteHead, text).
void print_warning(std::string_view text);
void print_note(std::string_view text);

// A name or path for a line on stdout: printable(), uncut.
std::string shown(std::string_view name);
// `text` made printable (uncut) and a newline, on stdout.
void print_output(std::string_view text);

}  // namespace ndr::cli
