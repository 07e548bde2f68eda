// ndrender: render animations of n-dimensional objects.
//
// main() only wires the subcommands (renderer/cli/) to CLI11 and turns errors into exit codes:
// ndr::Error → its one-line message and code; anything else → "internal error" and 4.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"ndrender: render animations of n-dimensional objects"};
  app.set_version_flag("--version", "ndrender 0.1.0");
  app.require_subcommand(1);
  app.fallthrough();

  ndr::cli::CommandResult result;
  CLI::App* interp = app.add_subcommand("interp", "Interpolate rotations or Gaussians");
  interp->require_subcommand(1);
  ndr::cli::add_interp_rotation_command(*interp, result);
  ndr::cli::add_interp_gaussian_command(*interp, result);
  ndr::cli::add_bhattacharyya_command(app, result);
  ndr::cli::add_check_command(app, result);
  ndr::cli::add_render_command(app, result);
  ndr::cli::add_compare_command(app, result);
  ndr::cli::add_export_command(app, result);
  ndr::cli::add_frames_command(app, result);
  ndr::cli::add_experiment_command(app, result);

  try {
    app.parse(argc, argv);  // runs the chosen subcommand's callback
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ndr::ExitCode::kBadInput);
  } catch (const ndr::Error& e) {
    std::fprintf(stderr, "ndrender: error: %s\n", e.what());
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ndrender: internal error: %s\n", e.what());
    return static_cast<int>(ndr::ExitCode::kInternal);
  }
  return result.exit_code;
}
