#include <ndrender/scene/scene_key_table.h>

namespace ndr {

std::span<const SceneKey* const> scene_key_table() {
  using namespace scene_key;
  static constexpr const SceneKey* kTable[] = {&kDim,
                                               &kFrames,
                                               &kFps,
                                               &kLoop,
                                               &kWidth,
                                               &kHeight,
                                               &kBackgroundAlpha,
                                               &kAntialias,
                                               &kProjection,
                                               &kFocalLength,
                                               &kEyeDistance,
                                               &kCameraScale,
                                               &kCameraMargin,
                                               &kCameraInterpolation,
                                               &kObjectInterpolation,
                                               &kShapeScale,
                                               &kSigma,
                                               &kSegments,
                                               &kClip,
                                               &kSizeRange,
                                               &kOpacity,
                                               &kEdgeWidth,
                                               &kVertexRadius,
                                               &kDepthCue,
                                               &kDepthCueStrength,
                                               &kFaceOpacity,
                                               &kCellShrink,
                                               &kDotRadius,
                                               &kTrailEvery,
                                               &kTrailLength,
                                               &kTourType,
                                               &kTourTargets,
                                               &kTourSeed,
                                               &kFramesPerTarget,
                                               &kFontSize,
                                               &kOverlayMargin,
                                               &kAnchor,
                                               &kOffset,
                                               &kItemSize,
                                               &kAxesLength,
                                               &kColorBarLength,
                                               &kHidden,
                                               &kHiddenDash,
                                               &kEdgeDash,
                                               &kCull,
                                               &kFaceShading};
  return kTable;
}

}  // namespace ndr
