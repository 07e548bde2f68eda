// `ndrender check SCENE`: load and validate a scene without rendering it. Prints a one-paragraph
// summary (scene_summary.h) and exits 0; a bad scene is exit code 2 with every error found in
// one pass (core/input_errors.h: up to 20, in the order of the file), each one line
// "ndrender: error: file:line:col: /pointer: …", and a note when there were more. (`render` and
// the other commands print the first error only.) The overlay is prepared as render prepares it
// (overlay/overlay_prepare.h): an unknown font and LaTeX that does not typeset (or a missing
// LaTeX) are errors here too, and the typeset texts are cached for the render.
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/scene_warnings.h>
#include <ndrender/core/input_errors.h>
#include <ndrender/overlay/overlay_prepare.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/scene/scene_summary.h>

#include <cstdio>
#include <string>

namespace ndr::cli {

void add_check_command(CLI::App& app, CommandResult& result) {
  CLI::App* check = app.add_subcommand(
      "check", "Load and validate a scene file; print a summary of what it would render");
  auto scene_path = std::make_shared<std::string>();
  check
      ->add_option("scene", *scene_path,
                   "The scene file (JSON with comments, see scenes/README.md)")
      ->required();
  check->callback([scene_path, &result] {
    try {
      const Scene scene = load_scene(*scene_path);
      prepare_overlay(scene);
      print_scene_warnings(scene);
      print_output(summarize_scene(scene));
    } catch (const InputErrors& errors) {
      for (const InputError& e : errors.errors()) print_message(kErrorHead, e.what());
      if (errors.found() > errors.errors().size())
        print_note(std::to_string(errors.found() - errors.errors().size()) +
                   " more errors not shown (the first " + std::to_string(errors.errors().size()) +
                   " in the file are)");
      result.exit_code = static_cast<int>(ExitCode::kBadInput);
    }
  });
}

}  // namespace ndr::cli
