#pragma once
// print_scene_warnings: the warnings of a built scene (Scene::warnings, and the eye clearance of
// projection/eye_clearance.h) on stderr, one line each,
// "ndrender: warning: <where>: <what>; <what to do>". check, render and export print them the same
// way (cli/message.h's print_warning); a warning never changes the exit code.

#include <ndrender/scene/scene.h>

namespace ndr::cli {

// `threads`: for the eye clearance check (≤ 0: every core).
void print_scene_warnings(const Scene& scene, int threads = 0);

}  // namespace ndr::cli
