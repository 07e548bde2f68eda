#pragma once
// What main() says about a command line that CLI11 could not parse (one line, exit
// 2). CLI11's own message is kept, except where it hides what went wrong:
//   - a missing or misspelt command: CLI11 says "A subcommand is required" even for
//     `ndrender rendr scene.json`; this names the word, the nearest command, and the choices:
//       unknown command "rendr" (did you mean "render"?); expected one of interp, …, experiment
//       export needs a command; expected one of gltf, pov
//   - an option or argument given as an empty string (`--frames ""`), which CLI11 accepts and
//     the commands would read as "not given" (check_no_empty_values, after parsing):
//       --frames is empty; expected a value (Frame range A-B, A- or A (inclusive, 0-based))

#include <CLI/CLI.hpp>
#include <string>

namespace ndr::cli {

std::string parse_error_message(CLI::App& app, const CLI::ParseError& error);

// Throws CLI::ValidationError naming the first option or positional argument of the parsed
// commands whose value is an empty string. Call it from the root app's parse-complete callback,
// before any command runs.
void check_no_empty_values(CLI::App& app);

}  // namespace ndr::cli
