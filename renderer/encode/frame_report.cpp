#include <ndrender/encode/frame_report.h>

namespace ndr {

std::string FrameReport::describe() const {
  switch (status) {
    case FrameStatus::kComplete:
      return "complete";
    case FrameStatus::kMissing:
      return "missing";
    case FrameStatus::kUnreadable:
      return "cannot be read: " + detail;
    case FrameStatus::kWrongSize:
    case FrameStatus::kWrongType:
      return "is " + detail;
    case FrameStatus::kUndecodable:
      return "cannot be decoded: " + detail;
  }
  return detail;
}

}  // namespace ndr
