#pragma once
// Scene: the built, validated scene, ready to render. build_scene() (scene_builder.h) makes it
// from a SceneDescription (the parsed file, with source locations); tests and tools may also
// build one directly. Every value here is already checked: renderers trust it.
//
// Conventions: n-D points are columns of an n×V matrix. Times are in frames. Colours are linear
// light (not sRGB). Sizes on screen are in pixels. The defaults of the values a scene key sets
// are the key's (scene_key_table.h).

#include <ndrender/geometry/polytope_faces.h>
#include <ndrender/geometry/polytope_section.h>
#include <ndrender/geometry/wire_mesh.h>
#include <ndrender/math/gaussian_path.h>
#include <ndrender/math/hyperplane_path.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/scene/overlay.h>
#include <ndrender/scene/scene_key_table.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

struct LinearRgb {
  float r = 0, g = 0, b = 0;
  friend bool operator==(const LinearRgb&, const LinearRgb&) = default;  // by value (−0 == +0)
};

// Edge and WireMesh (vertices and edges in the object's own frame) are in geometry/wire_mesh.h.

enum class DepthCue {
  kNone,
  kFade,  // farther along the removed axes → dimmer
  kHue,   // farther along the removed axes → hue shifts toward depth_color
};

// Edges behind the faces drawn in front of them (scenes/README.md, Hidden lines and culling).
enum class HiddenLines { kShow, kDashed, kHide };
// Facets facing away from the first eye: drawn, or not (kBack).
enum class Culling { kNone, kBack };
// Faces lit from a fixed light (raster/face_lighting.h): not, one shade a face, or per corner.
enum class FaceShading { kNone, kFlat, kSmooth };

// A dash pattern along a stroke, in pixels of the final image: `on` drawn, then `off` left out,
// repeated from the start of each edge. on + off = 0: solid. A dash of length 0 is a dot.
struct DashPattern {
  float on = 0, off = 0;
  bool dashed() const { return on + off > 0; }
  friend bool operator==(const DashPattern&, const DashPattern&) = default;
};

struct ObjectStyle {
  LinearRgb edge_color{0.9f, 0.9f, 0.95f};
  LinearRgb vertex_color{1.0f, 0.55f, 0.1f};
  float opacity = scene_key::kOpacity.fallback<float>();  // multiplies edges, vertices and trails
  float edge_width_px = scene_key::kEdgeWidth.fallback<float>();
  float vertex_radius_px = scene_key::kVertexRadius.fallback<float>();  // 0: no vertex dots
  DepthCue depth_cue = static_cast<DepthCue>(scene_key::kDepthCue.fallback<int>());
  // 0..1: how much the farthest point is dimmed or shifted
  float depth_cue_strength = scene_key::kDepthCueStrength.fallback<float>();
  LinearRgb depth_color{0.1f, 0.3f, 1.0f};  // for kHue
  // Faces (mesh.faces) are drawn when face_opacity > 0, each filled with face_color (or the
  // object's face_colors), depth-cued like the edges, alpha opacity × face_opacity.
  LinearRgb face_color{0.16f, 0.42f, 0.78f};
  float face_opacity = scene_key::kFaceOpacity.fallback<float>();
  HiddenLines hidden = static_cast<HiddenLines>(scene_key::kHidden.fallback<int>());
  DashPattern hidden_dash{static_cast<float>((*scene_key::kHiddenDash.pair_default)[0]),
                          static_cast<float>((*scene_key::kHiddenDash.pair_default)[1])};
  DashPattern edge_dash;  // solid unless the style sets edge_dash
  Culling cull = static_cast<Culling>(scene_key::kCull.fallback<int>());
  FaceShading face_shading = static_cast<FaceShading>(scene_key::kFaceShading.fallback<int>());
};

// The path of chosen vertices across frames, drawn as dots (the paper's Fig. 1).
struct Trail {
  std::vector<std::uint32_t> vertices;  // indices into the object's mesh
  LinearRgb color{0.0f, 0.0f, 0.0f};
  float dot_radius_px = scene_key::kDotRadius.fallback<float>();
  int every = scene_key::kTrailEvery.fallback<int>();  // a dot every `every` frames
  // How many frames back; 0 = from the first frame of the animation.
  int length = scene_key::kTrailLength.fallback<int>();

  // The trail-dot rule, its one home: frame f shows the dot of frame k when
  //   max(0, f − length) ≤ k ≤ f  (length 0: from the first frame)  and  k ≡ 0 (mod every),
  // so the dots stay where they were drawn instead of crawling along the path.
  bool shows(int k, int f) const { return k % step() == 0 && k >= oldest_shown(f) && k <= f; }
  // The first k that frame f shows (a multiple of `every`; > f when it shows none).
  int oldest_shown(int f) const {
    const int first = length > 0 ? std::max(0, f - length) : 0;
    return (first + step() - 1) / step() * step();
  }
  // The most dots one trail vertex has in any frame of a frame_count-frame animation.
  int most_shown(int frame_count) const {
    const int span = std::max(0, frame_count - 1);
    return (length > 0 ? std::min(length, span) : span) / step() + 1;
  }
  int step() const { return std::max(1, every); }
};

// Colour maps for colour from data (scene/color_map.h).
enum class ColorMapKind { kOkabeIto, kViridis, kMagma, kCividis };

// What an object's colours from data mean, for the legend and the colour bar: the color_by
// column's categories and their colours, or its numeric map and range.
struct ColorKey {
  std::string column;  // empty: no colour from data
  std::vector<std::string> categories;
  std::vector<LinearRgb> category_colors;
  std::optional<ColorMapKind> map;  // numbers
  double low = 0, high = 1;
};

// A guided tour's projection pursuit index at each of its targets, for `ndrender check`.
struct TourRecord {
  std::string index_name;  // "holes", …; empty for other motion
  std::vector<double> index;
};

// A moving cut (scenes/README.md, Slices): what is drawn of a sliced object is its section by the
// world-frame hyperplane path(t), in place in n-D (projection/drawn_mesh.h). A slice tour's slab
// (scenes/README.md, Slice tours) is the same for a point set, about the projection plane.
struct ObjectSlice {
  // kSection: polytopes and meshes, cut exactly; kGaussian: the conditional Gaussian's ellipsoid;
  // kSlab: point sets, the points near the hyperplane; kPlaneSlab: point sets, the points near
  // the affine d-plane a + span F(t), F(t) the object's projection frame (scene_pose.h).
  enum class Kind { kSection, kGaussian, kSlab, kPlaneSlab };
  Kind kind = Kind::kSection;
  HyperplanePath path;  // in the world frame (not for kPlaneSlab)
  // Point sets: the points within `thickness` of the hyperplane are drawn, with `fade` at the
  // opacity 1 − |distance|/thickness. kPlaneSlab: the points p with ‖(I − FFᵀ)(p − anchor)‖ ≤
  // thickness (object coordinates), the others at `outside_opacity` (0: hidden).
  double thickness = scene_key::kSliceThickness.fallback<double>();
  bool fade = scene_key::kSliceFade.fallback<bool>();
  Eigen::VectorXd anchor;
  double outside_opacity = scene_key::kTourSliceOutsideOpacity.fallback<double>();
  // Polytopes and meshes: the segments and face sides the cut needs (geometry/polytope_section.h).
  SectionTables tables;
  // Gaussians: the (n−1)-D unit template (its principal axes and the circles in their planes),
  // with a zero n-th row, that the section's conditional Gaussian stretches into the hyperplane.
  WireMesh gaussian_template;
};

struct SceneObject {
  std::string name;
  // For a Gaussian, the unit template: principal axes and circles in the planes of pairs of axes.
  // mesh.faces and mesh.cells are built only when the object draws them; an exporter that needs
  // them calls ensure_faces() (scene/object_faces.h).
  WireMesh mesh;
  // The generated polytope the mesh is (kNone for files, meshes, points, Gaussians): what
  // ensure_faces() builds its faces and cells from.
  FacedShape faced_shape = FacedShape::kNone;
  ObjectStyle style;
  std::vector<Trail> trails;
  PosePath motion;  // object frame → world, per frame
  TourRecord tour;  // what a guided tour found (empty otherwise)
  // For a Gaussian object: at time t, a template point u is first mapped to μ(t) +
  // E(t)·diag(s·√λ(t))·u.
  std::optional<GaussianPath> gaussian;
  // s: the ellipsoid drawn at s standard deviations
  double gaussian_scale = scene_key::kSigma.fallback<double>();
  // Per vertex, from data (a point file's color_by and size_by), an OFF file's colours or
  // per_vertex_colors; empty: the style's colour and radius for every vertex.
  std::vector<LinearRgb> vertex_colors;
  std::vector<float> vertex_radii_px;  // in steps of kVertexRadiusStep px
  // Per face (mesh.faces), e.g. the colour of the cell a face was drawn for, or an OFF file's
  // (built only when the faces are drawn); empty: the style's face_color for every face.
  std::vector<LinearRgb> face_colors;
  // Per edge (mesh.edges), from an OFF file's edge lines or per_edge_colors; empty: the style's
  // edge_color.
  std::vector<LinearRgb> edge_colors;
  static constexpr float kVertexRadiusStep = 0.25f;  // so that few coverage tables serve them
  ColorKey color_key;
  std::vector<VertexLabel> labels;   // text that follows vertices (overlay.h)
  std::vector<ObjectArrow> arrows;   // vectors drawn with the overlay (overlay.h)
  std::optional<ObjectSlice> slice;  // draw the section by a moving hyperplane instead

  // Whether the rasteriser draws the vertices as dots, and the faces.
  bool draws_dots() const { return style.vertex_radius_px > 0 || !vertex_radii_px.empty(); }
  bool draws_faces() const { return style.face_opacity > 0 && !mesh.faces.empty(); }
};

// kStereographic: the first step (n → n−1) is the stereographic projection from the unit sphere
// (projection_chain.h); the later steps are perspective.
enum class ProjectionKind { kPerspective, kOrthographic, kStereographic };

// One step of the perspective chain (method.md §3), removing the last coordinate y_i:
//   y'_k = f · y_k / (y_i + d),  k < i.
struct ProjectionStep {
  double focal_length = scene_key::kFocalLength.fallback<double>();  // f
  double eye_distance = scene_key::kEyeDistance.fallback<double>();  // d
};

// A Schlegel diagram (scenes/README.md, Schlegel diagrams; scene/schlegel_view.h): the eye just
// outside facet `facet` of object `object`, on the facet's outward normal. `base` is the frame the
// camera's own keys turn in: view = R_kᵀ·(baseᵀ(world) − t_k), where baseᵀ(x) = Sᵀ(x − o).
struct SchlegelView {
  int object = 0;
  std::size_t facet = 0;
  std::vector<std::uint32_t> facet_vertices;  // the framing fits these (projection/framing.h)
  Pose base;
};

struct Camera {
  ProjectionKind kind = static_cast<ProjectionKind>(scene_key::kProjection.fallback<int>());
  // steps[0] takes n → n−1, steps[1] takes n−1 → n−2, …, the last takes 3 → 2: n−2 steps.
  std::vector<ProjectionStep> steps;
  // Pixels per unit of the final 2-D image plane. nullopt: fit the image over the whole animation
  // (one scale and centre for every frame, so the picture does not jitter).
  std::optional<double> scale;
  // The fraction of the shorter image side kept free when fitting.
  double margin = scene_key::kCameraMargin.fallback<double>();
  PosePath motion;  // the camera frame in the world; view = Rᵀ·(world − translation)
  std::optional<SchlegelView> schlegel;  // its base frame comes before `motion`
};

struct ImageSettings {
  int width = scene_key::kWidth.fallback<int>();
  int height = scene_key::kHeight.fallback<int>();
  LinearRgb background{0.02f, 0.02f, 0.03f};
  float background_alpha = scene_key::kBackgroundAlpha.fallback<float>();
  // Quality 0 (none) … 3 (best); see the rasteriser.
  int antialias = scene_key::kAntialias.fallback<int>();
};

struct AnimationSettings {
  int frame_count = 1;
  double fps = scene_key::kFps.fallback<double>();
  // The animation repeats with period frame_count: frame N ≡ frame 0 (spins complete their turns
  // at frame N, not at frame N − 1).
  bool loop = scene_key::kLoop.fallback<bool>();
};

struct Scene {
  std::string name;         // used for the default output folder out/<name>/
  std::string source_path;  // the scene file, for messages and metadata
  int dim = 4;              // n ≥ 2
  AnimationSettings animation;
  ImageSettings image;
  Camera camera;
  std::vector<SceneObject> objects;
  Overlay overlay;  // text and legends over the frame
  // Problems that do not stop a render, one line each ("<where>: <what>; <what to do>"), printed
  // by check, render and export (cli/scene_warnings.h).
  std::vector<std::string> warnings;
  // The memory its file took to read (SceneDescription::read_bytes), for estimate_cost().
  double read_bytes = 0;

  // Whether any text or legend is drawn over the frames.
  bool has_overlay() const {
    if (overlay.has_items()) return true;
    for (const SceneObject& o : objects)
      if (!o.labels.empty() || !o.arrows.empty()) return true;
    return false;
  }
};

}  // namespace ndr
