#include <ndrender/core/json_reader.h>
#include <ndrender/core/number_text.h>
#include <ndrender/scene/pose_path_builder.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_settings_builder.h>
#include <ndrender/scene/scene_value_check.h>

#include <algorithm>
#include <cmath>

namespace ndr {
namespace {

// "focal_length" or "eye_distance": one value for every projection step n → n−1, …, 3 → 2, or a
// list of one per step.
std::vector<double> per_step(const std::optional<NumberList>& list, bool single,
                             const SceneKey& key, int n) {
  const std::size_t steps = static_cast<std::size_t>(n - 2);
  std::vector<double> values(steps, key.fallback<double>());
  if (!list) return values;
  if (single) {
    std::fill(values.begin(), values.end(), checked(list->values[0], key));
    return values;
  }
  if (list->values.size() != steps)
    fail(list->where, JsonDocument::value_name(list->where) + " lists " +
                          std::to_string(list->values.size()) + " values; expected " +
                          std::to_string(steps) +
                          ", one per projection step n → n−1, …, 3 → 2 (n = " + std::to_string(n) +
                          "), or a single number for every step");
  for (std::size_t i = 0; i < steps; ++i) values[i] = checked(list->values[i], key);
  return values;
}

}  // namespace

Camera camera(BuildState& state, const CameraDescription& cd) {
  Camera c;
  c.kind = static_cast<ProjectionKind>(name_index_or(cd.projection, scene_key::kProjection));
  if (c.kind == ProjectionKind::kStereographic && state.dim < 3)
    fail(cd.projection->where,
         "a stereographic projection takes the unit circle of a 2-D scene to a line, not a "
         "picture; expected dim ≥ 3, or another projection");
  const std::vector<double> f =
      per_step(cd.focal_length, cd.focal_length_single, scene_key::kFocalLength, state.dim);
  const std::vector<double> e =
      per_step(cd.eye_distance, cd.eye_distance_single, scene_key::kEyeDistance, state.dim);
  for (std::size_t i = 0; i < f.size(); ++i) c.steps.push_back({f[i], e[i]});
  if (cd.scale) c.scale = checked(*cd.scale, scene_key::kCameraScale);
  c.margin = value_or<double>(cd.margin, scene_key::kCameraMargin);
  c.motion = pose_path(state, cd.keys, cd.interpolation, scene_key::kCameraInterpolation, cd.ease);
  state.note_frames(cd.keys);
  return c;
}

AnimationSettings animation(const BuildState& state) {
  const SceneDescription& d = state.description;
  AnimationSettings a;
  // Without "frames", the animation runs to the last key, so a scene need not repeat it.
  if (d.animation && d.animation->frames) {
    a.frame_count = static_cast<int>(checked(*d.animation->frames, scene_key::kFrames));
  } else {
    // With "loop", the last key is frame N ≡ frame 0, the first frame not rendered.
    const double last = state.last_key_frame;
    const double frames =
        state.loops() ? std::max(1.0, std::ceil(last)) : std::max(0.0, std::ceil(last)) + 1;
    if (frames > kMaxFrames)
      fail(state.last_key_where, "this key at frame " + number_text(last, 10) +
                                     " would make the animation " + number_text(frames, 10) +
                                     " frames long; expected the last key below frame " +
                                     format_count(kMaxFrames) +
                                     " (the most frames a scene may have), or an explicit "
                                     "\"animation\": {\"frames\": N}");
    a.frame_count = static_cast<int>(frames);
  }
  a.loop = d.animation ? value_or(d.animation->loop, scene_key::kLoop)
                       : scene_key::kLoop.fallback<bool>();
  if (d.animation) a.fps = value_or<double>(d.animation->fps, scene_key::kFps);
  return a;
}

ImageSettings image(const BuildState& state) {
  ImageSettings im;
  if (!state.description.image) return im;
  const ImageDescription& id = *state.description.image;
  im.width = value_or<int>(id.width, scene_key::kWidth);
  im.height = value_or<int>(id.height, scene_key::kHeight);
  if (const std::string problem = image_size_problem(im.width, im.height); !problem.empty())
    fail(id.width ? id.width->where : id.height->where,
         "the image is " + problem + "; expected a smaller image");
  im.antialias = value_or<int>(id.antialias, scene_key::kAntialias);
  if (id.background) {
    for (const double x : {id.background->value.r, id.background->value.g, id.background->value.b})
      if (!(x >= 0 && x <= 1))
        fail(id.background->where, "\"background\" has the component " + number_text(x, 10) +
                                       "; expected sRGB components 0 … 1, or \"#rrggbb\"");
    im.background = linear_from_srgb(id.background->value);
  }
  im.background_alpha = value_or<float>(id.background_alpha, scene_key::kBackgroundAlpha);
  return im;
}

}  // namespace ndr
