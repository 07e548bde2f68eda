#include <ndrender/cli/message.h>
#include <ndrender/core/error.h>

#include <cstdio>

namespace ndr::cli {

std::string message_line(std::string_view head, std::string_view text) {
  std::string line(head);
  line += ": ";
  const std::size_t room =
      kMaxMessageChars > head.size() + 2 ? kMaxMessageChars - head.size() - 2 : 1;
  line += printable_capped(text, room);
  line += '\n';
  return line;
}

void print_message(std::string_view head, std::string_view text) {
  const std::string line = message_line(head, text);
  std::fwrite(line.data(), 1, line.size(), stderr);
  std::fflush(stderr);
}

void print_warning(std::string_view text) { print_message(kWarningHead, text); }
void print_note(std::string_view text) { print_message(kNoteHead, text); }

std::string shown(std::string_view name) { return printable(name, std::string::npos); }

void print_output(std::string_view text) {
  std::string line = printable(text, std::string::npos);
  line += '\n';
  std::fwrite(line.data(), 1, line.size(), stdout);
}

}  // namespace ndr::cli
