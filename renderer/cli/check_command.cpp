// `ndrender check SCENE`: load and validate a scene without rendering it. Prints a one-paragraph
// summary (scene_summary.h) and exits 0; a bad scene is an InputError, which main() prints as one
// line "ndrender: error: file:line:col: …" with exit code 2.
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/scene_warnings.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/scene/scene_summary.h>

#include <cstdio>
#include <string>

namespace ndr::cli {

void add_check_command(CLI::App& app, CommandResult&) {
  CLI::App* check = app.add_subcommand(
      "check", "Load and validate a scene file; print a summary of what it would render");
  auto scene_path = std::make_shared<std::string>();
  check
      ->add_option("scene", *scene_path,
                   "The scene file (JSON with comments, see scenes/README.md)")
      ->required();
  check->callback([scene_path] {
    const Scene scene = load_scene(*scene_path);
    print_scene_warnings(scene);
    print_output(summarize_scene(scene));
  });
}

}  // namespace ndr::cli
