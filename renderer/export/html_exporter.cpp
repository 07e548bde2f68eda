// HtmlExporter: the viewer page, its data filled into the embedded template.
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/export/html_exporter.h>
#include <ndrender/export/viewer_blob.h>
#include <ndrender/export/viewer_data.h>
#include <ndrender/export/viewer_page.h>

#include <string_view>
#include <utility>
#include <vector>

namespace ndr {
namespace {

std::string html_text(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The template with each marker replaced by its value, markers found in the template only (never
// in a value already put in).
std::string filled(std::string_view page,
                   const std::vector<std::pair<std::string_view, std::string>>& values) {
  std::string out;
  std::size_t from = 0;
  for (const auto& [marker, value] : values) {
    const std::size_t at = page.find(marker, from);
    NDR_DCHECK(at != std::string_view::npos);  // the template has the markers in this order
    out.append(page.substr(from, at - from));
    out += value;
    from = at + marker.size();
  }
  out.append(page.substr(from));
  return out;
}

// The page draws the paper's chain of straight perspective (or orthographic) steps over whole
// objects: a section that changes from frame to frame, a stereographic camera's arcs and a
// Schlegel camera's eye are not its, and are refused rather than drawn wrong.
void check_viewable(const Scene& scene) {
  const SourceLocation where{scene.source_path, 0, 0, ""};
  const std::string rest =
      "; expected a scene without it, or `ndrender render` (README, See it first)";
  for (const SceneObject& o : scene.objects)
    if (o.slice)
      throw InputError(where, "object '" + printable(o.name) +
                                  "' is sliced, and the HTML viewer draws whole objects" + rest);
  if (scene.camera.kind == ProjectionKind::kStereographic)
    throw InputError(
        where, "the HTML viewer draws straight edges, not a stereographic camera's arcs" + rest);
  if (scene.camera.schlegel)
    throw InputError(where, "the HTML viewer has no Schlegel camera" + rest);
}

}  // namespace

std::string viewer_html(const Scene& scene, const ViewerOptions& options) {
  check_viewable(scene);
  const FrameRange frames =
      options.frames.value_or(FrameRange{0, std::max(0, scene.animation.frame_count - 1)});
  ViewerBlob blob;
  const std::string data = blob.encode(viewer_data(scene, frames, blob));
  const std::string title =
      scene.overlay.title ? scene.overlay.title->text + " · " + scene.name : scene.name;
  return filled(viewer_page_template(), {{"@NDR_TITLE@", html_text(title) + " · ndrender"},
                                         {"@NDR_HEAD@", options.extra_head},
                                         {"@NDR_DATA@", data}});
}

void export_html(const Scene& scene, const std::filesystem::path& path,
                 const ViewerOptions& options) {
  write_file_atomically(path, viewer_html(scene, options));
}

}  // namespace ndr
