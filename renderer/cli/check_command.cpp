// `ndrender check SCENE`: load and validate a scene without rendering it. Prints a one-paragraph
// summary (scene_summary.h) and exits 0; a bad scene is exit code 2 with every error found in
// one pass (core/input_errors.h: up to 20, in the order of the file), each one line
// "ndrender: error: file:line:col: /pointer: …", and a note when there were more. (`render` and
// the other commands print the first error only.) The overlay is prepared as render prepares it
// (overlay/overlay_prepare.h): an unknown font and LaTeX that does not typeset (or a missing
// LaTeX) are errors here too, and the typeset texts are cached for the render.
//
// `ndrender check SCENE --pose T [--object K]` prints instead object K's pose at frame T (any real
// frame; scene/scene_pose.h, the numbers of Python's Scene.pose and the HTML viewer's pose()):
// a comment line, the n rows of R, a comment line, then t on one line, world = R·p + t, entries
// at 17 significant digits (math/matrix_io.h). The overlay is not prepared for it.
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/cli/scene_warnings.h>
#include <ndrender/core/error.h>
#include <ndrender/core/input_errors.h>
#include <ndrender/core/number_text.h>
#include <ndrender/math/matrix_io.h>
#include <ndrender/overlay/overlay_prepare.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/scene/scene_pose.h>
#include <ndrender/scene/scene_summary.h>

#include <cstdio>
#include <string>

namespace ndr::cli {
namespace {

struct CheckOptions {
  std::string scene;
  double pose_frame = 0;
  int object = 0;
};

std::string pose_text(const Scene& scene, std::size_t object, double frame) {
  const Pose pose = object_pose(scene, object, frame);
  return "# object " + std::to_string(object) + " '" + shown(scene.objects[object].name) +
         "' at frame " + number_text(frame, 17) + ": R (" + std::to_string(scene.dim) + " × " +
         std::to_string(scene.dim) + "), world = R·p + t\n" + format_matrix(pose.rotation) +
         "# t\n" + format_matrix(pose.translation.transpose());
}

}  // namespace

void add_check_command(CLI::App& app, CommandResult& result) {
  CLI::App* check = app.add_subcommand(
      "check", "Load and validate a scene file; print a summary of what it would render");
  auto options = std::make_shared<CheckOptions>();
  check
      ->add_option("scene", options->scene,
                   "The scene file (JSON with comments, see scenes/README.md)")
      ->required();
  CLI::Option* pose = add_real_option(
      *check, "--pose", options->pose_frame,
      "Print the object's pose (R, t) at this frame (any real frame) instead of the summary", {});
  pose->default_str("");
  add_integer_option(*check, "--object", options->object,
                     "With --pose: the object's index in \"objects\" (default 0)",
                     kNonNegativeIntegers)
      ->needs(pose);
  check->callback([options, pose, &result] {
    try {
      const Scene scene = load_scene(options->scene);
      if (pose->count() > 0) {
        const auto object = static_cast<std::size_t>(options->object);
        if (object >= scene.objects.size())
          throw InputError("--object is " + std::to_string(object) +
                           "; expected an object index 0 … " +
                           std::to_string(scene.objects.size() - 1));
        print_scene_warnings(scene);
        const std::string text = pose_text(scene, object, options->pose_frame);
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
        return;
      }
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
