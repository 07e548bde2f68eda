#pragma once
// ProgressMeter: how far a render is — frames done of the total, the rate, and the time left —
// as one line for a terminal's progress bar. It formats; the caller decides where it goes (the
// render command draws it on stderr when stderr is a terminal, and stays quiet otherwise).
//
// The rate counts only frames actually rendered (resumed frames cost nothing), and the time
// left is the frames still to render at that rate.

#include <optional>
#include <string>

namespace ndr {

class ProgressMeter {
 public:
  explicit ProgressMeter(int total) : total_(total) {}

  // `rendered` frames drawn and `skipped` frames found done, `elapsed_seconds` since the start.
  void update(int rendered, int skipped, double elapsed_seconds);

  int done() const { return rendered_ + skipped_; }
  int total() const { return total_; }
  double frames_per_second() const;            // 0 until a frame is rendered
  std::optional<double> seconds_left() const;  // nullopt until a rate is known

  // "[###########---------]  12/48 frames   9.8 fps  ETA 0:04" (bar_width characters of bar).
  std::string line(int bar_width = 28) const;

 private:
  int total_;
  int rendered_ = 0;
  int skipped_ = 0;
  double elapsed_ = 0;
};

// "0:04", "12:30", "1:02:03".
std::string format_duration(double seconds);

}  // namespace ndr
