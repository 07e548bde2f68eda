// ndrender: render animations of n-dimensional objects.
//
// main() only wires the subcommands (renderer/cli/) to CLI11 and turns errors into exit codes,
// each error as one line through cli/message.h:
//   --help, --version            → printed to stdout, 0
//   a CLI11 parse error          → "ndrender: error: <message>", 2 (cli/parse_error_message.h)
//   ndr::Error                   → "ndrender: error: <its message>", its code
//   anything else                → "ndrender: internal error: <what>", 4

#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/parse_error_message.h>
#include <ndrender/core/error.h>

#include <CLI/CLI.hpp>
#include <exception>

namespace {

void add_commands(CLI::App& app, ndr::cli::CommandResult& result) {
  app.set_version_flag("--version", "ndrender 0.1.0");
  app.require_subcommand(1);
  app.fallthrough();
  // Before any command's callback runs: no option or argument given as "".
  app.parse_complete_callback([&app] { ndr::cli::check_no_empty_values(app); });
  CLI::App* interp = app.add_subcommand("interp", "Interpolate rotations or Gaussians");
  interp->require_subcommand(1);
  ndr::cli::add_interp_rotation_command(*interp, result);
  ndr::cli::add_interp_gaussian_command(*interp, result);
  ndr::cli::add_bhattacharyya_command(app, result);
  ndr::cli::add_check_command(app, result);
  ndr::cli::add_render_command(app, result);
  ndr::cli::add_compare_command(app, result);
  ndr::cli::add_export_command(app, result);
  ndr::cli::add_preview_command(app, result);
  ndr::cli::add_frames_command(app, result);
  ndr::cli::add_experiment_command(app, result);
}

}  // namespace

int main(int argc, char** argv) {
  using ndr::cli::print_message;
  CLI::App app{"ndrender: render animations of n-dimensional objects"};
  ndr::cli::CommandResult result;
  try {
    add_commands(app, result);
    app.parse(argc, argv);  // runs the chosen subcommand's callback
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --help-all, --version
  } catch (const CLI::ParseError& e) {
    print_message(ndr::cli::kErrorHead, ndr::cli::parse_error_message(app, e));
    return static_cast<int>(ndr::ExitCode::kBadInput);
  } catch (const ndr::Error& e) {
    print_message(ndr::cli::kErrorHead, e.what());
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    print_message(ndr::cli::kInternalErrorHead, e.what());
    return static_cast<int>(ndr::ExitCode::kInternal);
  }
  return result.exit_code;
}
