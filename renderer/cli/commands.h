#pragma once
// Each subcommand of the ndrender executable lives in its own file in renderer/cli/ and registers
// itself on the CLI11 app. A command's callback does its work and throws ndr::Error on bad input;
// main() turns that into one line on stderr and an exit code (core/error.h).

#include <CLI/CLI.hpp>

namespace ndr::cli {

// The exit code a command asks for when it finishes without an error (e.g. `compare` → 1 when
// frames differ). Commands set it; main() returns it.
struct CommandResult {
  int exit_code = 0;
};

// `interp` has two subcommands, each in its own file; they add themselves to the `interp` app.
void add_interp_rotation_command(CLI::App& interp, CommandResult& result);  // interp rotation
void add_interp_gaussian_command(CLI::App& interp, CommandResult& result);  // interp gaussian
void add_bhattacharyya_command(CLI::App& app, CommandResult& result);       // bhattacharyya G0 G1
void add_check_command(CLI::App& app, CommandResult& result);               // check SCENE
void add_render_command(CLI::App& app, CommandResult& result);              // render SCENE
void add_compare_command(CLI::App& app, CommandResult& result);             // compare REF SCENE|DIR
void add_export_command(CLI::App& app, CommandResult& result);              // export gltf|pov
void add_frames_command(CLI::App& app, CommandResult& result);              // frames SCENE
void add_experiment_command(CLI::App& app, CommandResult& result);          // experiment gaussian
void add_preview_command(CLI::App& app, CommandResult& result);             // preview SCENE

}  // namespace ndr::cli
