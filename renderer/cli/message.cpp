#include <ndrender/cli/message.h>
#include <ndrender/core/error.h>

#include <cstdio>

namespace ndr::cli {

std::string message_line(std::string_view head, std::string_view text) {
  std::string line(head);
  line += ": ";
  line += printable(text, std::string::npos);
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

}  // namespace ndr::cli
