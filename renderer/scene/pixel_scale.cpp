#include <ndrender/core/error.h>
#include <ndrender/scene/pixel_scale.h>

#include <algorithm>
#include <cmath>

namespace ndr {

void apply_pixel_scale(Scene& scene, double k) {
  NDR_DCHECK(k > 0);
  if (k == 1.0) return;
  auto scaled_side = [k](int side) {
    return static_cast<int>(std::max(1.0, std::min(1e9, std::round(side * k))));
  };
  scene.image.width = scaled_side(scene.image.width);
  scene.image.height = scaled_side(scene.image.height);
  const float kf = static_cast<float>(k);
  scene.overlay.pixel_scale *= kf;  // the overlay's sizes, applied when it is laid out
  for (SceneObject& object : scene.objects) {
    object.style.edge_width_px *= kf;
    object.style.vertex_radius_px *= kf;
    for (DashPattern* dash : {&object.style.edge_dash, &object.style.hidden_dash})
      dash->on *= kf, dash->off *= kf;
    for (Trail& trail : object.trails) trail.dot_radius_px *= kf;
  }
  if (scene.camera.scale) {
    *scene.camera.scale *= k;
  } else {
    // The fitted framing (framing.cpp) keeps margin·min(W, H) + widest stroke + 1 px free at each
    // side, the 1 px being the pixel filter's reach. All but that pixel scale with the image; the
    // 1× picture has k pixels of the k× image there, so the margin takes the other k − 1:
    // margin' · min(kW, kH) + 1 = k · (margin · min(W, H) + 1). Without it the k× picture is
    // about 1 % larger at 240×180, enough to move 1.6 px lines off their 1× pixels.
    const int shorter = std::min(scene.image.width, scene.image.height);
    scene.camera.margin += (k - 1.0) / shorter;
  }
}

}  // namespace ndr
