#pragma once
// FrameReport: whether a frame file on disk is complete, and if not, why. The result of the frame
// check (output/frame_files.h), which the image I/O module answers for the formats OpenImageIO
// reads (encode/image_io.h).

#include <string>

namespace ndr {

enum class FrameStatus {
  kComplete,
  kMissing,      // no file at that path
  kUnreadable,   // not a regular file, or OpenImageIO cannot open it as an image
  kWrongSize,    // an image of another width × height
  kUndecodable,  // the header is fine but the pixel data is truncated or corrupt
  kWrongType,    // an image of another kind than the render writes (a grey PNG, 16 bits for 8)
};

enum class FrameCheck { kHeaderOnly, kFullDecode };

struct FrameReport {
  FrameStatus status = FrameStatus::kMissing;
  std::string detail;  // OpenImageIO's message, or the size found; one line

  bool complete() const { return status == FrameStatus::kComplete; }
  // "missing", "cannot be read: …", "is 64×48 pixels, expected 320×240", "cannot be decoded: …",
  // "is a grey PNG at 8 bits, expected RGB at 8 bits".
  std::string describe() const;
};

}  // namespace ndr
