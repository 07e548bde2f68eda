#pragma once
// PovExporter: `ndrender export pov SCENE -o DIR [--render] [--frames A-B]`: one POV-Ray scene
// per frame, DIR/frame_0000.pov …, and with --render the PNGs beside them, DIR/frame_0000.png ….
//
// The n → 3 part of the projection is ndrender's (view_3d.h: the rasteriser's own chain, stopped
// at 3-D); the last step 3 → 2 is POV-Ray's perspective (or orthographic) camera, matched to
// ndrender's last step and framing (pov_camera.h), so POV-Ray renders ndrender's picture:
//  - edges → cones (flat look: radius ∝ distance from the eye, so the width on screen is the
//    style's edge width in pixels) or cylinders (beauty look: one world radius, thick near, thin
//    far); the colour is the mean of the two ends' depth-cued colours;
//  - vertices → spheres of the style's vertex radius, depth-cued; trail dots → spheres of the
//    trail's colour, at the frames trail.h shows;
//  - faces and cells the style draws (face_drawing.h) → one mesh2 per object, one colour per
//    triangle (the mean of its corners' depth-cued face colours), transmit 1 − α·face_opacity;
//  - an edge with an end behind the last eye is clipped at its near plane (w_3 = near_3, as the
//    rasteriser clips); an edge with an end behind an eye of the steps n … 4 is left out (the
//    rasteriser draws its front part), and an edge of zero length never reaches POV-Ray.
//
// Limit: at most kMaxPovObjectsPerFrame strokes per frame (InputError before anything is
// written): POV-Ray parses each object into about 1 KB, and the .pov text takes ~150 bytes.

#include <ndrender/export/pov_scene_writer.h>
#include <ndrender/export/povray_runner.h>
#include <ndrender/export/view_3d.h>
#include <ndrender/output/frame_selection.h>
#include <ndrender/scene/scene.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

inline constexpr std::size_t kMaxPovObjectsPerFrame = 500'000;

struct PovExportOptions {
  std::optional<FrameRange> frames;  // default: every frame
  PovLook look = PovLook::kFlat;
  bool render = false;  // run povray on the written frames
  int parallel = 0;     // povray processes at once (0: one per core)
  std::vector<std::string> quality{"+A0.3"};
};

// One frame as POV-Ray data.
PovFrame build_pov_frame(const View3d& view, int frame, PovLook look);

// Writes the frames (each atomically) and, with options.render, renders them. Returns the jobs
// (frame, .pov, .png) in frame order. Throws InputError for a bad range or a scene too large,
// OutputError for an output folder that cannot be made or written, and the runner's errors.
std::vector<PovrayJob> export_pov(const Scene& scene, const std::filesystem::path& dir,
                                  const PovExportOptions& options);

}  // namespace ndr
