#include <ndrender/output/progress.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ndr {

void ProgressMeter::update(int rendered, int skipped, double elapsed_seconds) {
  rendered_ = rendered;
  skipped_ = skipped;
  elapsed_ = elapsed_seconds;
}

double ProgressMeter::frames_per_second() const {
  return rendered_ > 0 && elapsed_ > 0 ? rendered_ / elapsed_ : 0.0;
}

std::optional<double> ProgressMeter::seconds_left() const {
  const double fps = frames_per_second();
  if (fps <= 0) return std::nullopt;
  return std::max(0, total_ - done()) / fps;
}

std::string format_duration(double seconds) {
  const long long s = std::max(0LL, static_cast<long long>(std::llround(seconds)));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld:%02lld", s / 60, s % 60);
  }
  return text;
}

std::string ProgressMeter::line(int bar_width) const {
  const double fraction = total_ > 0 ? std::clamp(double(done()) / total_, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(std::floor(fraction * bar_width));
  std::string bar = "[" + std::string(filled, '#') + std::string(bar_width - filled, '-') + "]";
  char text[128];
  const auto left = seconds_left();
  std::snprintf(text, sizeof text, " %*d/%d frames  %5.1f fps  ETA %s",
                static_cast<int>(std::to_string(total_).size()), done(), total_,
                frames_per_second(), left ? format_duration(*left).c_str() : "--:--");
  return bar + text;
}

}  // namespace ndr
