#pragma once
// VideoEncoder: one ffmpeg process that turns raw frames into a video file (video_format.h says
// which settings). ffmpeg is started with posix_spawn, never through a shell: every argument,
// the file name included, is data. Its standard input is a pipe that write_frame() fills, one
// frame at a time, in order; its messages go to an anonymous memory file (-v error: only
// errors), read back if it fails.
//
// The output is atomic like every other ndrender output (core/atomic_file.h): ffmpeg writes the
// AtomicFile's temporary through its descriptor (handed to it as fd 3, opened as
// /proc/self/fd/3, which Linux resolves to that same open file, also when mp4's +faststart
// reopens it), and finish() renames it into place only when ffmpeg exited 0. A failure or a
// destructor without finish() kills ffmpeg, and leaves no file under the target name.
//
// Which ffmpeg: $NDRENDER_FFMPEG if set, else `ffmpeg` on $PATH. SIGPIPE is ignored while an
// encoder exists (so a dead ffmpeg is an error from write(), not a killed renderer) and reset to
// the default in ffmpeg itself.

#include <ndrender/core/atomic_file.h>
#include <ndrender/encode/video_format.h>
#include <signal.h>
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

// The ffmpeg executable, or nullopt.
std::optional<std::filesystem::path> find_ffmpeg();

// find_ffmpeg(), or throws OutputError "<option>: ffmpeg not found on PATH (Debian: apt-get install
// -y --no-install-recommends ffmpeg; or set NDRENDER_FFMPEG)" (core/external_program.h's
// require_program). Call it before any work.
std::filesystem::path require_ffmpeg(const std::string& option = "--video");

// ffmpeg's message in its log: the first non-empty line (with -v error the first line is the
// cause; the last is often only "Broken pipe" or "Conversion failed!").
std::string ffmpeg_error_message(const std::string& log);

class VideoEncoder {
 public:
  // Starts ffmpeg. Throws OutputError naming `target` if the temporary cannot be created or
  // ffmpeg cannot be started.
  VideoEncoder(const std::filesystem::path& ffmpeg, const std::filesystem::path& target,
               const VideoSettings& settings, const VideoStream& stream);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // The bytes of one frame: width × height × raw_bytes_per_pixel(format).
  std::size_t frame_bytes() const { return frame_bytes_; }

  // Sends one frame (frame_bytes() bytes). Throws OutputError with ffmpeg's first error line if
  // ffmpeg has stopped reading.
  void write_frame(const std::uint8_t* pixels);

  // Ends the input, waits for ffmpeg, and renames the file into place. Throws OutputError with
  // ffmpeg's first error line when it failed.
  void finish();

 private:
  [[noreturn]] void fail(const std::string& what);
  int wait_for_ffmpeg();  // the raw waitpid status

  std::filesystem::path target_;
  AtomicFile file_;
  int log_fd_ = -1;
  int pipe_fd_ = -1;  // our end of ffmpeg's standard input
  pid_t pid_ = -1;
  std::size_t frame_bytes_ = 0;
  struct sigaction old_sigpipe_ {};
};

}  // namespace ndr
