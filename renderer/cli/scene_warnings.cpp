#include <ndrender/cli/message.h>
#include <ndrender/cli/scene_warnings.h>
#include <ndrender/projection/eye_clearance.h>
#include <ndrender/scene/scene_limits.h>

namespace ndr::cli {

void print_scene_warnings(const Scene& scene, int threads) {
  for (const std::string& w : scene.warnings) print_warning(w);
  if (const std::string slow = slow_frame_warning(scene); !slow.empty()) print_warning(slow);
  for (const std::string& m :
       eye_clearance_messages(scene, check_eye_clearance(scene, 4e8, threads)))
    print_warning(scene.source_path + ": " + m);
}

}  // namespace ndr::cli
