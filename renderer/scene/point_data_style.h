#pragma once
// point_data_style: colours and dot sizes of a point set from its data columns (scene keys
// color_by, color_map, color_range, clip, size_by, size_range; scenes/README.md).
//
//  color_by a column of categories (text, or numbers with "color_map": "okabe-ito"): category k
//    (in order of first appearance) takes the palette's colour k; more categories than the
//    palette's 8 colours is an error.
//  color_by a column of numbers: t = (v − low) / (high − low) over color_range [low, high]
//    (default: the column's smallest and largest value; all equal: t = ½), then the colour map
//    (default viridis) at t. A value outside the range takes the end colour with "clip": true
//    (default), and is an error naming the column and the row with "clip": false.
//  size_by a column of numbers: radius = r₀ + (r₁ − r₀)·(v − min)/(max − min) px over
//    size_range [r₀, r₁] (default [1.5, 6]), rounded to SceneObject::kVertexRadiusStep.

#include <ndrender/geometry/point_columns_reader.h>
#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_description.h>

namespace ndr {

// What the shape asks of the point file: its columns, and how to read color_by.
PointColumnsRequest point_columns_request(const ShapeDescription& shape, int dim);

// Sets object.vertex_colors and object.vertex_radii_px from the columns read. Throws InputError.
void apply_point_data_style(const ShapeDescription& shape, const PointColumns& columns,
                            const std::string& file, SceneObject& object);

// Whether the shape uses any key of named columns (a header is then required).
bool uses_point_columns(const ShapeDescription& shape);

}  // namespace ndr
