#pragma once
// HtmlExporter: `ndrender export html SCENE -o FILE.html`: the scene as one self-contained web page
// that draws its frames in the browser (plain WebGL2), turns it in n-D with the mouse, and plays
// the animation: every script and the data inline, nothing fetched, so it works from file:// and
// offline, and a server can send the same string (viewer_html).
//
// The page evaluates what the renderer evaluates, not baked pictures: the poses through their keys
// and decompositions (viewer_motion.h; eq. 13 at any t), the chain n-D → 2-D (eqs. 14-15, the
// same steps), the renderer's framing and depth range (projection/framing.h), the depth cue,
// capsule strokes with the renderer's coverage profile, trails, faces and the overlay
// (viewer_data.h holds what goes in). So `#frame=N&ui=0` shows the renderer's frame N. What it
// approximates: translucent faces and strokes are sorted per primitive by mean depth, not per
// pixel; faces are not anti-aliased and a face with a corner behind an eye is left out; spline
// paths and Gaussians are per-frame data (the page holds the nearest frame between frames).
//
// The page's code is renderer/viewer/ (viewer.html, viewer.css and the scripts listed in
// cmake/embed_viewer.cmake), embedded at build time (viewer_page.h).

#include <ndrender/output/frame_selection.h>
#include <ndrender/scene/scene.h>

#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

struct ViewerOptions {
  std::optional<FrameRange> frames;  // default: the whole animation
  // Markup added at the end of <head> (a server's reload script, say); empty for a file.
  std::string extra_head;
};

// The page, as one string (UTF-8 HTML).
std::string viewer_html(const Scene& scene, const ViewerOptions& options = {});

// Writes viewer_html() to `path`, atomically. Throws OutputError if it cannot.
void export_html(const Scene& scene, const std::filesystem::path& path,
                 const ViewerOptions& options = {});

}  // namespace ndr
