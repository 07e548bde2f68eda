#pragma once
// find_program: where an external tool that ndrender runs (ffmpeg for videos, povray for reference
// renders) is, the one rule for both:
//  - the environment variable `override_variable` (NDRENDER_FFMPEG, NDRENDER_POVRAY), when set and
//    not empty, names the executable; if it is not an executable regular file the result is
//    nullopt, never a silent fall-back to another copy;
//  - else the first executable regular file `name` in a folder of PATH (/usr/bin:/bin when PATH is
//    unset). The name is only looked up, never passed to a shell.
// require_program: find_program(), or the one error for a missing tool (exit 3), naming what
// needed it: "<option>: NDRENDER_X=<value> is not an executable" when the variable is set, else
// "<option>: <name> not found on PATH (Debian: <install>; or set NDRENDER_X)".
// read_tool_messages: what such a tool wrote into its message log; tool_failure: how it ended.

#include <ndrender/core/error.h>

#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

std::optional<std::filesystem::path> find_program(const std::string& name,
                                                  const char* override_variable);

// The error above (an OutputError with path() = option), for a tool find_program did not find.
OutputError missing_program(const std::string& name, const char* override_variable,
                            const std::string& option, const std::string& install);
// find_program(name, override_variable), or throws missing_program(…).
std::filesystem::path require_program(const std::string& name, const char* override_variable,
                                      const std::string& option, const std::string& install);

// How a tool that did not succeed ended, from its raw waitpid status: "<name> failed (exit 1)",
// or "<name> was killed by signal 9 (Killed)".
std::string tool_failure(const std::string& name, int status);

// Everything written so far to the descriptor `fd` of a tool's message log (a memfd given to the
// child as its stderr), read from the start with pread: the descriptor's offset is the child's.
std::string read_tool_messages(int fd);

}  // namespace ndr
