#pragma once
// apply_pixel_scale: render at K times a scene's resolution so that the picture is the 1× frame
// scaled up, not the same strokes drawn as hairlines on a bigger canvas (`render --pixel-scale K`).
//
// Every size that the scene gives in pixels is multiplied by K: the image's width and height
// (rounded to whole pixels), each style's edge_width and vertex_radius, each trail's dot_radius,
// an explicit camera scale (pixels per unit of the image plane), and the overlay's sizes and
// offsets (Overlay::pixel_scale). A fitted framing scales by
// itself (its margin is a fraction of the image) but for the one pixel it keeps for the filter's
// reach, which the camera margin makes up for, so that the framing is exactly k times the 1×. Not
// to be confused with a shape's "scale" or the camera's "scale" key, which are lengths in the
// scene.

#include <ndrender/scene/scene.h>

namespace ndr {

// k > 0. The new size is not checked here (check_image_size does that).
void apply_pixel_scale(Scene& scene, double k);

}  // namespace ndr
