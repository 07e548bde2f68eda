#pragma once
// Eye clearance: the frames at which some vertex of an object is behind an eye of the perspective
// chain, i.e. w_s = y_last + d_s ≤ near_s at some step s (projection_chain.h), so the eye is inside
// the object in that step's coordinates. It is one rule everywhere (scenes/README.md, camera):
// `check` and `render` warn with the frame ranges (the renderer clips such edges and drops such
// dots), and "ndrender export gltf" refuses the scene, since a glTF vertex cannot disappear.
//
// Every frame is checked, or an evenly spaced sample of them (first and last included) when
// frames × vertices × n² exceeds the budget (framing_sample_frames); ranges are then in sampled
// frames, and the warning says so. Orthographic cameras have no eyes: never a problem.

#include <ndrender/scene/scene.h>

#include <string>
#include <vector>

namespace ndr {

struct FrameSpan {
  int first = 0, last = 0;
};

struct EyeClearanceProblem {
  int object = 0;                 // index into scene.objects
  std::vector<FrameSpan> frames;  // contiguous ranges (in the frames checked)
};

struct EyeClearance {
  std::vector<EyeClearanceProblem> problems;
  bool sampled = false;  // not every frame was checked
};

// Every frame of the animation, or an even sample within the work budget (multiply-adds).
// `threads`: for the vertices of each frame (≤ 0: every core); the answer is the same for any.
EyeClearance check_eye_clearance(const Scene& scene, double work_budget = 4e8, int threads = 0);
// The given frames (ascending), e.g. those an export writes.
EyeClearance check_eye_clearance(const Scene& scene, const std::vector<int>& frames,
                                 int threads = 0);

// One message per object, without a location: "object 'x' has vertices behind an eye of the
// camera at frames 3–17, 40: …; expected …".
std::vector<std::string> eye_clearance_messages(const Scene& scene, const EyeClearance& clearance);

}  // namespace ndr
