#pragma once
// SceneKeyTable: the one declaration of every scene key that has a range, a default or a fixed
// set of names: its section, name, JSON type, bounds, default, and the "expected …" phrases of its
// messages. The parser reads a key's name and type phrase from here (scene_parser.cpp), the
// builder its bounds, range phrase and default (scene_value_check.h), and scene.h its defaults.
//
// A key's value v is admitted when  low ≤ v  (low < v when the bound is exclusive)  and
// v ≤ high  (v < high); an absent bound admits everything on its side. A list key (items = 2)
// holds two numbers, each admitted by the bounds. A `guard` bound only keeps the arithmetic
// that follows finite (a scale of 1e300): the schema states it, while the README and the messages
// may leave it out.
//
// Adding a key: declare it here and add it to scene_key_table() (scene_key_table.cpp), read it
// in the parser with read(…, scene_key::kX, …), check it in the builder with checked(…) or
// value_or(…), and describe it in scenes/scene.schema.json and in its table in scenes/README.md.
// SceneKeyTable.* (tests/scene/scene_key_table_test.cpp) then checks that the schema and the
// README state the same type, bounds, default and requiredness, and that the phrases state the
// bounds.

#include <ndrender/geometry/gaussian_ellipsoid_template.h>
#include <ndrender/scene/scene_limits.h>

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace ndr {

enum class SceneKeyType {
  kNumber,   // a JSON number
  kInteger,  // a whole JSON number
  kBoolean,  // true or false (default 0 or 1)
  kName,     // one of `names` (default: the index of the name)
};

struct SceneKeyBound {
  double value = 0;
  bool exclusive = false;  // low < v (or v < high) instead of ≤
  bool guard = false;      // only keeps the numbers finite: the README and messages may omit it
};

// Declared as SceneKey(section, name, type).with_low(…).with_high(…)…, each step a copy with one
// more property, so that a declaration names what it sets.
struct SceneKey {
  // As in scene_keys() ("style", "shape gaussian", …), or "shape" (every shape type that has the
  // key) or "overlay item" (every overlay item that has it).
  std::string_view section;
  std::string_view name;
  SceneKeyType type = SceneKeyType::kNumber;
  std::optional<SceneKeyBound> low, high;
  double multiple_of = 0;  // integers: a multiple of this (0: any)
  int items = 0;           // 0: one value; 2: a list [a, b] of two
  bool required = false;
  // The value when the key is absent; nullopt when it is required or computed from the scene
  // (scenes/README.md says how). Lists: pair_default.
  std::optional<double> default_value;
  std::optional<std::array<double, 2>> pair_default;
  // The parser's "expected …" for a value of the wrong JSON type.
  std::string_view type_expected;
  // The builder's "expected …" for a value out of range ("<key> is <v>; expected …"), or for an
  // unknown name ("unknown <what> \"<v>\"; expected …"; empty: "one of <names>").
  std::string_view range_expected;
  std::span<const std::string_view> names;  // kName, in the order of the enum they map to
  std::string_view what;                    // kName: "depth cue"

  // (with() comes first: clang needs a member template defined before a constant expression
  // uses it.)
 private:
  template <class Member, class Value>
  constexpr SceneKey with(Member SceneKey::*member, const Value& value) const {
    SceneKey copy = *this;
    copy.*member = value;
    return copy;
  }

 public:
  constexpr SceneKey(std::string_view section_name, std::string_view key_name, SceneKeyType t)
      : section(section_name), name(key_name), type(t) {}
  constexpr SceneKey with_low(SceneKeyBound b) const { return with(&SceneKey::low, b); }
  constexpr SceneKey with_high(SceneKeyBound b) const { return with(&SceneKey::high, b); }
  constexpr SceneKey with_multiple(double m) const { return with(&SceneKey::multiple_of, m); }
  constexpr SceneKey as_list(int n) const { return with(&SceneKey::items, n); }
  constexpr SceneKey as_required() const { return with(&SceneKey::required, true); }
  constexpr SceneKey with_default(double v) const { return with(&SceneKey::default_value, v); }
  constexpr SceneKey with_pair_default(double a, double b) const {
    return with(&SceneKey::pair_default, std::array<double, 2>{a, b});
  }
  constexpr SceneKey with_phrases(std::string_view type_phrase,
                                  std::string_view range_phrase = {}) const {
    return with(&SceneKey::type_expected, type_phrase)
        .with(&SceneKey::range_expected, range_phrase);
  }
  constexpr SceneKey with_names(std::span<const std::string_view> n, std::string_view w) const {
    return with(&SceneKey::names, n).with(&SceneKey::what, w);
  }

  constexpr bool admits(double v) const {
    if (low && !(low->exclusive ? v > low->value : v >= low->value)) return false;
    if (high && !(high->exclusive ? v < high->value : v <= high->value)) return false;
    return true;
  }
  // The default, for a key that has one.
  template <class T>
  constexpr T fallback() const {
    return static_cast<T>(*default_value);
  }
};

// Every key of this header, in the order of scenes/README.md.
std::span<const SceneKey* const> scene_key_table();

namespace scene_key {

constexpr SceneKeyBound at_least(double v) { return {v, false, false}; }
constexpr SceneKeyBound above(double v) { return {v, true, false}; }
constexpr SceneKeyBound at_most(double v) { return {v, false, false}; }
constexpr SceneKeyBound below(double v) { return {v, true, false}; }
constexpr SceneKeyBound guard(double v) { return {v, false, true}; }

// Numbers beyond these only overflow what follows (pixel coordinates, ellipsoid radii).
inline constexpr double kMaxLength = 1e12;
inline constexpr double kMaxSigma = 1e6;

// ---- top level, animation, image ---------------------------------------------------------------
inline constexpr SceneKey kDim =
    SceneKey("scene", "dim", SceneKeyType::kInteger)
        .with_low(at_least(kMinDim))
        .with_high(at_most(kMaxDim))
        .as_required()
        .with_phrases("the number of dimensions, an integer 2 … 64", "an integer 2 … 64");
inline constexpr SceneKey kFrames =
    SceneKey("animation", "frames", SceneKeyType::kInteger)
        .with_low(at_least(1))
        .with_high(at_most(kMaxFrames))
        .with_phrases("the number of frames, an integer ≥ 1", "an integer 1 … 1 000 000");
// At 0.01 fps a GIF frame lasts 100 s (its delay is a 16-bit count of 1/100 s), and frame/fps
// stays a normal float for glTF's key times at every frame count the limits allow.
inline constexpr SceneKey kFps =
    SceneKey("animation", "fps", SceneKeyType::kNumber)
        .with_low(at_least(0.01))
        .with_high(at_most(1000))
        .with_default(30)
        .with_phrases(
            "frames per second, a number 0.01 … 1000",
            "a number 0.01 … 1000 (a GIF holds frames up to 655 s long; glTF times are floats)");
inline constexpr SceneKey kLoop = SceneKey("animation", "loop", SceneKeyType::kBoolean)
                                      .with_default(0)
                                      .with_phrases("true or false");
inline constexpr SceneKey kWidth =
    SceneKey("image", "width", SceneKeyType::kInteger)
        .with_low(at_least(1))
        .with_high(at_most(kMaxImageSide))
        .with_default(1280)
        .with_phrases("the width in pixels, an integer", "an integer 1 … 16384 pixels");
inline constexpr SceneKey kHeight =
    SceneKey("image", "height", SceneKeyType::kInteger)
        .with_low(at_least(1))
        .with_high(at_most(kMaxImageSide))
        .with_default(720)
        .with_phrases("the height in pixels, an integer", "an integer 1 … 16384 pixels");
inline constexpr SceneKey kBackgroundAlpha =
    SceneKey("image", "background_alpha", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(at_most(1))
        .with_default(1)
        .with_phrases("the background's opacity, a number 0 … 1", "an opacity 0 … 1");
inline constexpr SceneKey kAntialias =
    SceneKey("image", "antialias", SceneKeyType::kInteger)
        .with_low(at_least(0))
        .with_high(at_most(3))
        .with_default(2)
        .with_phrases("the anti-aliasing quality, an integer 0 … 3",
                      "a quality 0 (none) … 3 (best)");

// ---- camera -------------------------------------------------------------------------------------
inline constexpr std::string_view kProjectionNames[] = {"perspective", "orthographic",
                                                        "stereographic"};
inline constexpr SceneKey kProjection =
    SceneKey("camera", "projection", SceneKeyType::kName)
        .with_default(0)
        .with_names(kProjectionNames, "projection")
        .with_phrases("\"perspective\", \"orthographic\" or \"stereographic\"",
                      "\"perspective\", \"orthographic\" or \"stereographic\"");
inline constexpr SceneKey kFocalLength =
    SceneKey("camera", "focal_length", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(guard(kMaxLength))
        .with_default(1)
        .with_phrases("a focal length > 0, or a list of them, one per projection step",
                      "a focal length > 0");
inline constexpr SceneKey kEyeDistance =
    SceneKey("camera", "eye_distance", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(guard(kMaxLength))
        .with_default(3)
        .with_phrases("a eye distance > 0, or a list of them, one per projection step",
                      "a eye distance > 0");
inline constexpr SceneKey kCameraScale =
    SceneKey("camera", "scale", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(guard(kMaxLength))
        .with_phrases("\"fit\" or the pixels per unit of the image plane, a number > 0",
                      "\"fit\" or a scale > 0 (pixels per unit)");
inline constexpr SceneKey kCameraMargin =
    SceneKey("camera", "margin", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(below(0.5))
        .with_default(0.08)
        .with_phrases("a fraction of the shorter image side, 0 ≤ margin < 0.5",
                      "a margin 0 ≤ margin < 0.5 (a fraction of the shorter image side)");
inline constexpr std::string_view kInterpolationNames[] = {"geodesic", "catmull-rom", "bspline"};
inline constexpr SceneKey kCameraInterpolation =
    SceneKey("camera", "interpolation", SceneKeyType::kName)
        .with_default(0)
        .with_names(kInterpolationNames, "interpolation")
        .with_phrases("an interpolation name: geodesic, catmull-rom, bspline");

// ---- objects and shapes -------------------------------------------------------------------------
inline constexpr SceneKey kObjectInterpolation =
    SceneKey("object", "interpolation", SceneKeyType::kName)
        .with_default(0)
        .with_names(kInterpolationNames, "interpolation")
        .with_phrases("an interpolation name: geodesic, catmull-rom, bspline");
inline constexpr SceneKey kShapeScale =
    SceneKey("shape", "scale", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(guard(kMaxLength))
        .with_default(1)
        .with_phrases("a scale factor > 0", "a scale factor > 0");
inline constexpr SceneKey kSigma =
    SceneKey("shape gaussian", "sigma", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(guard(kMaxSigma))
        .with_default(1)
        .with_phrases("the number of standard deviations drawn, a number > 0",
                      "a number of standard deviations > 0");
inline constexpr SceneKey kSegments = SceneKey("shape gaussian", "segments", SceneKeyType::kInteger)
                                          .with_low(at_least(4))
                                          .with_high(at_most(4096))
                                          .with_multiple(4)
                                          .with_default(kDefaultEllipseSegments)
                                          .with_phrases("the segments per ellipse, a multiple of 4",
                                                        "a multiple of 4 from 4 to 4096");
inline constexpr SceneKey kClip = SceneKey("shape points", "clip", SceneKeyType::kBoolean)
                                      .with_default(1)
                                      .with_phrases("true or false");
inline constexpr SceneKey kSizeRange =
    SceneKey("shape points", "size_range", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(at_most(64))
        .as_list(2)
        .with_pair_default(1.5, 6)
        .with_phrases("a range [smallest, largest] of dot radii in pixels",
                      "radii 0 < low ≤ high ≤ 64 pixels");

// ---- style and trails ---------------------------------------------------------------------------
inline constexpr SceneKey kOpacity = SceneKey("style", "opacity", SceneKeyType::kNumber)
                                         .with_low(at_least(0))
                                         .with_high(at_most(1))
                                         .with_default(1)
                                         .with_phrases("an opacity 0 … 1", "an opacity 0 … 1");
inline constexpr SceneKey kEdgeWidth =
    SceneKey("style", "edge_width", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(at_most(64))
        .with_default(1.5)
        .with_phrases("an edge width in pixels", "an edge width 0 … 64 pixels (0: no edges)");
inline constexpr SceneKey kVertexRadius =
    SceneKey("style", "vertex_radius", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(at_most(64))
        .with_default(2.5)
        .with_phrases("a vertex radius in pixels", "a vertex radius 0 … 64 pixels (0: no dots)");
inline constexpr std::string_view kDepthCueNames[] = {"none", "fade", "hue"};
inline constexpr SceneKey kDepthCue =
    SceneKey("style", "depth_cue", SceneKeyType::kName)
        .with_default(1)
        .with_names(kDepthCueNames, "depth cue")
        .with_phrases("\"none\", \"fade\" or \"hue\"", "\"none\", \"fade\" or \"hue\"");
inline constexpr SceneKey kDepthCueStrength =
    SceneKey("style", "depth_cue_strength", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(at_most(1))
        .with_default(0.6)
        .with_phrases("a strength 0 … 1", "a strength 0 … 1");
inline constexpr SceneKey kFaceOpacity =
    SceneKey("style", "face_opacity", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(at_most(1))
        .with_default(0)
        .with_phrases("a face opacity 0 … 1", "a face opacity 0 … 1 (0: no faces)");
inline constexpr SceneKey kCellShrink =
    SceneKey("style", "cell_shrink", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(below(1))
        .with_default(0.25)
        .with_phrases("a shrink factor 0 ≤ s < 1", "a shrink factor 0 ≤ s < 1 (0: cells touch)");
inline constexpr SceneKey kDotRadius =
    SceneKey("trail", "dot_radius", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(at_most(64))
        .with_default(2)
        .with_phrases("a dot radius in pixels", "a dot radius > 0 and ≤ 64 pixels");
inline constexpr SceneKey kTrailEvery =
    SceneKey("trail", "every", SceneKeyType::kInteger)
        .with_low(at_least(1))
        .with_high(guard(kMaxFrames))
        .with_default(1)
        .with_phrases("a dot every this many frames, an integer ≥ 1", "an integer ≥ 1");
inline constexpr SceneKey kTrailLength =
    SceneKey("trail", "length", SceneKeyType::kInteger)
        .with_low(at_least(0))
        .with_high(guard(kMaxFrames))
        .with_default(0)
        .with_phrases("how many frames back, an integer ≥ 0 (0: all)",
                      "an integer ≥ 0 (0: from the first frame)");

// ---- tours --------------------------------------------------------------------------------------
inline constexpr std::string_view kTourTypeNames[] = {"grand", "planned", "guided", "little",
                                                      "local"};
inline constexpr SceneKey kTourType =
    SceneKey("tour", "type", SceneKeyType::kName)
        .as_required()
        .with_names(kTourTypeNames, "tour type")
        .with_phrases(
            "\"grand\", \"planned\", \"guided\", \"little\" or \"local\"",
            "\"grand\" (random targets), \"planned\" (a list), \"guided\" (projection "
            "pursuit), \"little\" (the axis planes) or \"local\" (rocking about a plane)");
inline constexpr SceneKey kTourTargets =
    SceneKey("tour", "targets", SceneKeyType::kInteger)
        .with_low(at_least(1))
        .with_high(at_most(100000))
        .with_phrases(
            "the number of random targets (grand tour), or a list of targets (planned tour)",
            "an integer 1 … 100 000");
inline constexpr SceneKey kTourSeed =
    SceneKey("tour", "seed", SceneKeyType::kInteger)
        .with_low(at_least(0))
        .with_high(at_most(4611686018427387904.0))  // 2^62
        .with_default(1)
        .with_phrases("the random seed, an integer ≥ 0", "an integer 0 … 2^62");
inline constexpr SceneKey kFramesPerTarget =
    SceneKey("tour", "frames_per_target", SceneKeyType::kInteger)
        .with_low(at_least(1))
        .with_high(guard(kMaxFrames))
        .with_default(60)
        .with_phrases("the frames from one target to the next, an integer ≥ 1", "an integer ≥ 1");
inline constexpr std::string_view kTourPathNames[] = {"rotations", "planes"};
// No default value: "planes" for a point set seen orthographically, "rotations" otherwise.
inline constexpr SceneKey kTourPath =
    SceneKey("tour", "path", SceneKeyType::kName)
        .with_names(kTourPathNames, "tour path")
        .with_phrases("\"rotations\" or \"planes\"",
                      "\"rotations\" (the paper's geodesic of SO(n)) or \"planes\" (the "
                      "projection plane's geodesic)");
inline constexpr std::string_view kTourIndexNames[] = {"holes", "cmass", "lda", "pda"};
inline constexpr SceneKey kTourIndex =
    SceneKey("tour", "index", SceneKeyType::kName)
        .with_default(0)
        .with_names(kTourIndexNames, "projection pursuit index")
        .with_phrases("\"holes\", \"cmass\", \"lda\" or \"pda\"",
                      "\"holes\", \"cmass\", \"lda\" or \"pda\" (lda and pda need \"class\")");
inline constexpr SceneKey kTourAngle =
    SceneKey("tour", "angle", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(at_most(90))
        .with_default(45)
        .with_phrases("an angle in degrees > 0 and ≤ 90", "an angle > 0 and ≤ 90 degrees");
inline constexpr SceneKey kAngularSpeed =
    SceneKey("tour", "angular_speed", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(at_most(36000))
        .with_phrases("a speed in degrees per second > 0 and ≤ 36000",
                      "a speed > 0 and ≤ 36000 degrees per second");
// The slice tour's slab about the projection plane (scene.h, ObjectSlice::Kind::kPlaneSlab).
inline constexpr SceneKey kTourSliceHalfWidth =
    SceneKey("tour slice", "half_width", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(guard(kMaxLength))
        .as_required()
        .with_phrases("the slab's half-width, the largest distance from the plane, a number > 0",
                      "a half-width > 0");
inline constexpr SceneKey kTourSliceOutsideOpacity =
    SceneKey("tour slice", "outside_opacity", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(below(1))
        .with_default(0)
        .with_phrases(
            "the opacity of the points outside the slab, a number ≥ 0 and < 1 (0: "
            "hidden)",
            "a number ≥ 0 and < 1");

// ---- overlay ------------------------------------------------------------------------------------
inline constexpr double kMaxOverlayPixels = 100000;  // offsets, margins and lengths
inline constexpr SceneKey kFontSize =
    SceneKey("overlay", "font_size", SceneKeyType::kNumber)
        .with_low(at_least(1))
        .with_high(at_most(1000))
        .with_phrases("a font size in pixels", "a font size 1 … 1000 pixels");
inline constexpr SceneKey kOverlayMargin =
    SceneKey("overlay", "margin", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(at_most(kMaxOverlayPixels))
        .with_phrases("a margin in pixels", "a margin 0 … 100000 pixels");
inline constexpr SceneKey kLatex =
    SceneKey("overlay", "latex", SceneKeyType::kBoolean)
        .with_default(1)
        .with_phrases(
            "true (text between $…$ is typeset by LaTeX) or false (dollars are plain text)");
inline constexpr std::string_view kAnchorNames[] = {"top-left",    "top",    "top-right",
                                                    "left",        "center", "right",
                                                    "bottom-left", "bottom", "bottom-right"};
inline constexpr SceneKey kAnchor =
    SceneKey("overlay item", "anchor", SceneKeyType::kName)
        .with_names(kAnchorNames, "anchor")
        .with_phrases(
            "an anchor: top-left, top, top-right, left, center, right, bottom-left, "
            "bottom or bottom-right");
inline constexpr SceneKey kOffset =
    SceneKey("overlay item", "offset", SceneKeyType::kNumber)
        .with_low(at_least(-kMaxOverlayPixels))
        .with_high(at_most(kMaxOverlayPixels))
        .as_list(2)
        .with_pair_default(0, 0)
        .with_phrases("an offset [dx, dy] in pixels", "an offset within ±100000 pixels");
inline constexpr SceneKey kItemSize =
    SceneKey("overlay item", "size", SceneKeyType::kNumber)
        .with_low(at_least(1))
        .with_high(at_most(1000))
        .with_phrases("a font size in pixels", "a font size 1 … 1000 pixels");
inline constexpr SceneKey kAxesLength =
    SceneKey("overlay axes", "length", SceneKeyType::kNumber)
        .with_low(at_least(1))
        .with_high(at_most(kMaxOverlayPixels))
        .with_phrases("the longest axis' length in pixels", "a length 1 … 100000 pixels");
inline constexpr SceneKey kColorBarLength =
    SceneKey("overlay color bar", "length", SceneKeyType::kNumber)
        .with_low(at_least(1))
        .with_high(at_most(kMaxOverlayPixels))
        .with_phrases("the colour bar's length in pixels", "a length 1 … 100000 pixels");

// ---- overlay: label placement, drawing order, legend layout, labels and arrows ----------------
inline constexpr std::string_view kLabelPlacementNames[] = {"auto", "fixed"};
inline constexpr SceneKey kLabelPlacement =
    SceneKey("overlay", "label_placement", SceneKeyType::kName)
        .with_default(0)
        .with_names(kLabelPlacementNames, "label placement")
        .with_phrases("\"auto\" or \"fixed\"",
                      "\"auto\" (each label beside its dot where it overlaps nothing) or "
                      "\"fixed\" (up and right of its dot)");
inline constexpr double kMaxZ = 1000;
inline constexpr SceneKey kItemZ =
    SceneKey("overlay item", "z", SceneKeyType::kNumber)
        .with_low(at_least(-kMaxZ))
        .with_high(at_most(kMaxZ))
        .with_default(0)
        .with_phrases("a drawing order, a number −1000 … 1000", "a number −1000 … 1000");
inline constexpr std::string_view kLegendPositionNames[] = {
    "top-left", "top",         "top-right", "left",         "center",
    "right",    "bottom-left", "bottom",    "bottom-right", "best"};
inline constexpr SceneKey kLegendPosition =
    SceneKey("overlay legend", "position", SceneKeyType::kName)
        .with_names(kLegendPositionNames, "legend position")
        .with_phrases(
            "an anchor: top-left, top, top-right, left, center, right, bottom-left, bottom or "
            "bottom-right, or best");
inline constexpr SceneKey kLegendColumns =
    SceneKey("overlay legend", "columns", SceneKeyType::kInteger)
        .with_low(at_least(1))
        .with_high(at_most(64))
        .with_default(1)
        .with_phrases("the number of columns, an integer 1 … 64", "an integer 1 … 64");
inline constexpr SceneKey kLabelAnchor =
    SceneKey("label", "anchor", SceneKeyType::kName)
        .with_names(kAnchorNames, "anchor")
        .with_phrases(
            "an anchor: top-left, top, top-right, left, center, right, bottom-left, "
            "bottom or bottom-right");
inline constexpr SceneKey kLabelOffset =
    SceneKey("label", "offset", SceneKeyType::kNumber)
        .with_low(at_least(-kMaxOverlayPixels))
        .with_high(at_most(kMaxOverlayPixels))
        .as_list(2)
        .with_pair_default(0, 0)
        .with_phrases("an offset [dx, dy] in pixels", "an offset within ±100000 pixels");
inline constexpr SceneKey kLabelZ =
    SceneKey("label", "z", SceneKeyType::kNumber)
        .with_low(at_least(-kMaxZ))
        .with_high(at_most(kMaxZ))
        .with_default(0)
        .with_phrases("a drawing order, a number −1000 … 1000", "a number −1000 … 1000");
inline constexpr SceneKey kArrowWidth =
    SceneKey("arrow", "width", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(at_most(64))
        .with_default(1.5)
        .with_phrases("an arrow's width in pixels", "a width > 0 and ≤ 64 pixels");
inline constexpr SceneKey kArrowZ =
    SceneKey("arrow", "z", SceneKeyType::kNumber)
        .with_low(at_least(-kMaxZ))
        .with_high(at_most(kMaxZ))
        .with_default(0)
        .with_phrases("a drawing order, a number −1000 … 1000", "a number −1000 … 1000");

// ---- style: hidden lines, culling, dashes and lit faces ----------------------------------------
inline constexpr std::string_view kHiddenNames[] = {"show", "dashed", "hide"};
inline constexpr SceneKey kHidden =
    SceneKey("style", "hidden", SceneKeyType::kName)
        .with_default(0)
        .with_names(kHiddenNames, "hidden-line mode")
        .with_phrases("\"show\", \"dashed\" or \"hide\"", "\"show\", \"dashed\" or \"hide\"");
inline constexpr SceneKey kHiddenDash =
    SceneKey("style", "hidden_dash", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(at_most(1000))
        .as_list(2)
        .with_pair_default(4, 3)
        .with_phrases("a dash pattern [on, off] in pixels", "dash lengths 0 … 1000 pixels");
inline constexpr SceneKey kEdgeDash =
    SceneKey("style", "edge_dash", SceneKeyType::kNumber)
        .with_low(at_least(0))
        .with_high(at_most(1000))
        .as_list(2)
        .with_phrases("a dash pattern [on, off] in pixels", "dash lengths 0 … 1000 pixels");
inline constexpr std::string_view kCullNames[] = {"none", "back"};
inline constexpr SceneKey kCull = SceneKey("style", "cull", SceneKeyType::kName)
                                      .with_default(0)
                                      .with_names(kCullNames, "cull mode")
                                      .with_phrases("\"none\" or \"back\"", "\"none\" or \"back\"");
inline constexpr std::string_view kFaceShadingNames[] = {"none", "flat", "smooth"};
inline constexpr SceneKey kFaceShading =
    SceneKey("style", "face_shading", SceneKeyType::kName)
        .with_default(0)
        .with_names(kFaceShadingNames, "face shading")
        .with_phrases("\"none\", \"flat\" or \"smooth\"", "\"none\", \"flat\" or \"smooth\"");
// ---- views: slices and Schlegel diagrams
// ---------------------------------------------------------
inline constexpr SceneKey kSliceOffset =
    SceneKey("slice", "offset", SceneKeyType::kNumber)
        .with_low(guard(-kMaxLength))
        .with_high(guard(kMaxLength))
        .with_default(0)
        .with_phrases("the hyperplane's signed distance from the origin, a number", "a number");
inline constexpr SceneKey kSliceKeyOffset =
    SceneKey("slice key", "offset", SceneKeyType::kNumber)
        .with_low(guard(-kMaxLength))
        .with_high(guard(kMaxLength))
        .with_phrases("the hyperplane's signed distance from the origin, a number", "a number");
inline constexpr SceneKey kSliceThickness =
    SceneKey("slice", "thickness", SceneKeyType::kNumber)
        .with_low(above(0))
        .with_high(guard(kMaxLength))
        .with_default(0.1)
        .with_phrases("the half-width of the slab of points drawn, a number > 0",
                      "a half-width > 0");
inline constexpr SceneKey kSliceFade =
    SceneKey("slice", "fade", SceneKeyType::kBoolean).with_default(0).with_phrases("true or false");
inline constexpr SceneKey kSchlegelFacet =
    SceneKey("schlegel", "facet", SceneKeyType::kInteger)
        .with_low(at_least(0))
        .with_high(guard(4294967295.0))
        .as_required()
        .with_phrases("the facet's index, an integer ≥ 0", "an integer ≥ 0");

}  // namespace scene_key
}  // namespace ndr
