// PLACEHOLDER until its owner lands the real command; it registers nothing yet.
#include "cli/commands.h"

namespace ndr::cli {

void add_frames_command(CLI::App&, CommandResult&) {}

}  // namespace ndr::cli
