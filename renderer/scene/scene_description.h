#pragma once
// SceneDescription: a scene file as parsed — plain data that mirrors the file's keys, before any
// default, range check or shape generation. Every value carries the SourceLocation (file, line,
// column, JSON pointer) of its text, so that build_scene() (scene_builder.h) can report
// "file:line:col: …; expected …" for problems it finds later.
//
// The parser (scene_parser.h) has already checked the structure: every key is known, every value
// has the right JSON type (integers are whole numbers, colours are "#rrggbb" or [r, g, b]).
// Absent keys are empty optionals; build_scene() applies the defaults documented in
// scenes/README.md.

#include <ndrender/core/error.h>
#include <ndrender/geometry/mesh_arrays.h>
#include <ndrender/geometry/point_table.h>
#include <ndrender/scene/motion_description.h>
#include <ndrender/scene/number_table.h>
#include <ndrender/scene/shape_type.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

template <class T>
struct Located {
  T value{};
  SourceLocation where;
};

template <class T>
using Field = std::optional<Located<T>>;

// An sRGB colour with components in 0 … 1 (as written; "#rrggbb" is divided by 255).
struct SrgbColor {
  double r = 0, g = 0, b = 0;
};

struct NumberList {  // [x, y, …]
  SourceLocation where;
  std::vector<Located<double>> values;
};

struct MatrixDescription {  // [[…], […], …], row by row
  SourceLocation where;
  std::vector<NumberList> rows;
};

struct PlaneRotationDescription {  // [i, j, degrees]
  SourceLocation where;
  Located<long long> i, j;
  Located<double> degrees;
};

struct PoseKeyDescription {
  SourceLocation where;
  Located<double> frame;
  std::optional<MatrixDescription> matrix;
  std::optional<std::vector<PlaneRotationDescription>> rotations;
  SourceLocation rotations_where;
  std::optional<NumberList> translation;
  std::optional<PlaneAngleListDescription> turn;  // a relative key, instead of rotations/matrix
  std::optional<EaseDescription> ease;            // the segment ending at this key
};

// A tour's "slice": the slab of points near the projection plane (the slice tour).
struct TourSliceDescription {
  SourceLocation where;
  Located<double> half_width;
  Field<double> outside_opacity;
  std::optional<NumberList> anchor;  // absent: the points' mean
};

// "tour": generated keys (scene/tour.h). "grand": `targets` Haar-random poses from `seed`;
// "planned": the listed targets (each a key without "frame").
struct TourDescription {
  SourceLocation where;
  Located<std::string> type;
  Field<long long> target_count;            // grand
  std::vector<PoseKeyDescription> targets;  // planned
  SourceLocation targets_where;
  Field<long long> seed, frames_per_target;
  Field<std::string> path;                    // "rotations" or "planes" (default: from the scene)
  Field<double> angular_speed;                // degrees per second, instead of frames_per_target
  Field<std::string> index;                   // guided: the projection pursuit index
  Field<std::string> class_column;            // guided lda, pda: the point file's class column
  Field<double> angle;                        // local: degrees from the start plane
  std::optional<TourSliceDescription> slice;  // points: draw only the slab about the plane
};

struct KeyListDescription {
  SourceLocation where;
  std::vector<PoseKeyDescription> keys;
};

struct GaussianKeyDescription {
  SourceLocation where;
  Located<double> frame;
  NumberList mean;
  MatrixDescription cov;  // a full matrix, or one row holding the diagonal (cov_is_diagonal)
  bool cov_is_diagonal = false;
  std::optional<EaseDescription> ease;
};

// Colours per element: a list, one per element in order, or a map {"<index>": colour, …} that
// colours the listed elements only. The parser has checked that each key is a decimal index
// ("0", "12": no sign, no leading zero); the builder checks its range.
struct ElementColorsDescription {
  SourceLocation where;
  bool is_map = false;
  std::vector<Located<SrgbColor>> colors;     // the list, or the map's values in the text's order
  std::vector<Located<std::string>> indices;  // the map's keys (each at its key), with `colors`
};

struct ShapeDescription {
  SourceLocation where;
  Located<ShapeType> type;  // written as a string "hypercube" or as {"type": "hypercube", …}
  Field<double> scale;
  Field<std::string> file;  // "off", "points": relative to the scene file's folder
  // "points" given in memory in place of a file (Python's Scene.from_dict with numpy arrays). The
  // build takes its coordinates (no copy of a large array), so such a description builds once.
  std::shared_ptr<PointTable> point_table;
  // "mesh" given in memory the same way: its arrays in place of "vertices", "edges", "faces"
  // (each of those given as a list instead stays in the fields below).
  std::shared_ptr<MeshArrays> mesh_arrays;
  // "mesh": the vertices (a row each), the edges (two vertex indices each) and the faces
  // (polygons, their vertex indices in cyclic order), compact (number_table.h).
  std::optional<NumberTable> vertices, edges, faces;
  // "mesh", "off": colours per vertex and per edge (named apart from the style's vertex_color and
  // edge_color, so that a misspelt style key still gets a useful nearest-name hint)
  std::optional<ElementColorsDescription> per_vertex_colors, per_edge_colors;
  // "gaussian": either keys, or one mean and cov (a Gaussian that does not change)
  std::optional<std::vector<GaussianKeyDescription>> gaussian_keys;
  SourceLocation gaussian_keys_where;
  std::optional<NumberList> mean;
  std::optional<MatrixDescription> cov;
  bool cov_is_diagonal = false;
  Field<std::string> method;
  Field<double> sigma;
  Field<long long> segments;
  // "points": coordinates, colours and sizes from named columns (point_columns_reader.h)
  std::optional<std::vector<Located<std::string>>> columns;
  Field<std::string> color_by, color_map, size_by;
  // "classes": the categories of color_by in the order they take colours and legend rows
  std::optional<std::vector<Located<std::string>>> classes;
  SourceLocation classes_where;
  std::optional<NumberList> color_range, size_range;
  Field<bool> clip;
};

struct StyleDescription {
  SourceLocation where;
  Field<SrgbColor> edge_color, vertex_color, depth_color, face_color;
  Field<double> opacity, edge_width, vertex_radius, depth_cue_strength, face_opacity, cell_shrink;
  Field<std::string> depth_cue;
  // Hidden lines, culling, dashes and lit faces.
  Field<std::string> hidden, cull, face_shading;
  std::optional<NumberList> hidden_dash, edge_dash;
  // Cells: a palette or one colour per cell, and the cells to draw.
  std::optional<std::vector<Located<SrgbColor>>> cell_colors;
  SourceLocation cell_colors_where;
  std::optional<std::vector<Located<long long>>> cells;
  SourceLocation cells_where;
};

struct TrailDescription {
  SourceLocation where;
  std::vector<Located<long long>> vertices;
  SourceLocation vertices_where;
  Field<SrgbColor> color;
  Field<double> dot_radius;
  Field<long long> every, length;
};

// A vertex label {"vertex": i, "text": "…", "anchor": …, "offset": [dx, dy], "z": …}.
struct LabelDescription {
  SourceLocation where;
  Located<long long> vertex;
  Located<std::string> text;
  Field<std::string> anchor;
  std::optional<NumberList> offset;
  Field<double> z;
};

// An arrow {"from": […], "to": […] or "vector": […], "color", "width", "label", "z"}.
struct ArrowDescription {
  SourceLocation where;
  std::optional<NumberList> from, to, vector;
  Field<SrgbColor> color;
  Field<double> width, z;
  Field<std::string> label;
};

// One item of the overlay: true/false, a string (the title's text), or an object with its keys.
// Keys an item does not have stay empty (the parser refuses them).
struct OverlayItemDescription {
  SourceLocation where;
  bool on = true;
  Field<std::string> text, format, anchor, object, label;
  std::optional<NumberList> offset;
  Field<double> size, length, z;
  std::optional<std::vector<Located<std::string>>> names;
  SourceLocation names_where;
  // The legend: "order" (entry names), "position" (an anchor or "best"), "columns".
  std::optional<std::vector<Located<std::string>>> order;
  SourceLocation order_where;
  Field<std::string> position;
  Field<long long> columns;
};

struct OverlayDescription {
  SourceLocation where;
  Field<double> font_size, margin;
  Field<SrgbColor> color;
  Field<std::string> label_placement;
  Field<bool> latex;
  Field<std::string> latex_preamble, font;
  std::optional<OverlayItemDescription> title, counter, axes, legend, color_bar;
};

// "slice": a cut by a hyperplane n·x = d (scene/slice_builder.h), fixed or through keys.
struct SliceKeyDescription {
  SourceLocation where;
  Located<double> frame;
  std::optional<NumberList> normal;  // absent: the previous key's (the first key's: the slice's)
  Field<double> offset;
  std::optional<EaseDescription> ease;  // the segment ending at this key
};

struct SliceDescription {
  SourceLocation where;
  std::optional<NumberList> normal;
  Field<double> offset;
  std::optional<std::vector<SliceKeyDescription>> keys;
  SourceLocation keys_where;
  std::optional<EaseDescription> ease;  // the default for its keys
  Field<double> thickness;              // points: the slab's half-width
  Field<bool> fade;                     // points: fade with the distance from the hyperplane
};

struct ObjectDescription {
  SourceLocation where;
  std::vector<LabelDescription> labels;
  SourceLocation labels_where;
  std::vector<ArrowDescription> arrows;
  Field<std::string> name;
  ShapeDescription shape;
  std::optional<StyleDescription> style;
  std::vector<TrailDescription> trails;
  std::optional<KeyListDescription> keys;
  Field<std::string> interpolation;
  std::optional<EaseDescription> ease;            // the default for its keys
  std::optional<PlaneAngleListDescription> spin;  // [[i, j, turns], …]
  std::optional<TourDescription> tour;            // instead of keys
  std::optional<SliceDescription> slice;
};

// "schlegel": the eye just outside one facet of an object (scene/schlegel_view.h).
struct SchlegelDescription {
  SourceLocation where;
  Located<long long> facet;
  Field<std::string> object;  // absent: the first object
};

struct CameraDescription {
  SourceLocation where;
  Field<std::string> projection;
  std::optional<NumberList> focal_length,
      eye_distance;  // one value: a list of length 1 marked single
  bool focal_length_single = false, eye_distance_single = false;
  Field<double> scale;  // absent or "fit": fit the image
  Field<double> margin;
  std::optional<KeyListDescription> keys;
  Field<std::string> interpolation;
  std::optional<EaseDescription> ease;
  std::optional<PlaneAngleListDescription> spin;
  std::optional<SchlegelDescription> schlegel;
};

struct ImageDescription {
  SourceLocation where;
  Field<long long> width, height, antialias;
  Field<SrgbColor> background;
  Field<double> background_alpha;
};

struct AnimationDescription {
  SourceLocation where;
  Field<long long> frames;
  Field<double> fps;
  Field<bool> loop;
};

struct SceneDescription {
  std::string file;       // as given to the loader
  std::string directory;  // where relative file names are taken from
  SourceLocation where;   // the root object
  Field<std::string> name;
  Located<long long> dim;
  std::optional<AnimationDescription> animation;
  std::optional<ImageDescription> image;
  std::optional<CameraDescription> camera;
  std::optional<OverlayDescription> overlay;
  std::vector<ObjectDescription> objects;
  SourceLocation objects_where;
  // The memory the file took to read, at its peak (the text, its JSON tree and this
  // description's lists that grow with the file): the cost model's reading (scene_limits.h).
  double read_bytes = 0;
};

}  // namespace ndr
