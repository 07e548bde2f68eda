#pragma once
// VideoEncoder: one ffmpeg process that turns raw frames into a video file (video_format.h says
// which settings). ffmpeg is started with posix_spawn, never through a shell: every argument,
// the file name included, is data. Its standard input is a pipe that write_frame() fills, one
// frame at a time, in order; its messages go to an anonymous memory file (-v error: only
// errors), read back if it fails. A GIF takes two runs (video_format.h): the frames go to the
// first, which writes the palette and a lossless copy of the frames to two temporaries beside the
// target; finish() then runs the second, which maps them into the GIF. So no run holds more than
// a few frames in memory; the copy costs disk instead (FFV1: line art compresses well).
//
// The output is atomic like every other ndrender output (core/atomic_file.h): ffmpeg writes the
// AtomicFile's temporary through its descriptor (handed to it as fd 3, opened as
// /proc/self/fd/3, which Linux resolves to that same open file, also when mp4's +faststart
// reopens it), and finish() renames it into place only once ffmpeg's success is proven, not
// assumed: it exited 0, it wrote no message at all (with -v error any message is an error:
// ffmpeg can log "Error writing trailer: No space left on device" and still exit 0), and the file
// is a whole container of its format (video_container.h). A failure, an interrupt while ffmpeg
// finishes, or a destructor without finish() kills ffmpeg (SIGKILL, then reaped), and leaves no
// file under the target name; the encoder also registers ffmpeg and the temporary with
// core/interrupt_cleanup.h, so that a second interrupt, which ends the process at once, kills
// ffmpeg and removes the temporaries too. A GIF's intermediates are temporaries by the same
// naming (".<name>.palette.XXXXXX.tmp.png", ".<name>.frames.XXXXXX.tmp.mkv"), so `frames --clean`
// finds what a killed run left.
//
// ffmpeg's failures name how it ended: "ffmpeg failed (exit 1): <its first line>", "ffmpeg was
// killed by signal 9 (Killed)", "ffmpeg reported an error and exited 0: <line>", "ffmpeg exited 0
// but the .mp4 is not whole: no moov box (the index, written last)".
//
// Which ffmpeg: $NDRENDER_FFMPEG if set, else `ffmpeg` on $PATH. SIGPIPE is ignored while an
// encoder exists (so a dead ffmpeg is an error from write(), not a killed renderer) and reset to
// the default in ffmpeg itself.

#include <ndrender/core/atomic_file.h>
#include <ndrender/core/interrupt_cleanup.h>
#include <ndrender/encode/video_format.h>
#include <signal.h>
#include <sys/types.h>

#include <atomic>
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
// cause; the last is often only "Broken pipe" or "Conversion failed!"), or "no message".
std::string ffmpeg_error_message(const std::string& log);

// How an ffmpeg that did not succeed ended (a raw waitpid status), with its log: "ffmpeg failed
// (exit 1): <first line>", "ffmpeg was killed by signal 9 (Killed)[: <first line>]".
std::string ffmpeg_failure(int status, const std::string& log);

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

  // Sends one frame (frame_bytes() bytes); true when it was sent. While ffmpeg is not reading,
  // *cancel is looked at every 100 ms: when it is true, the frame is given up and it returns
  // false. Throws OutputError with how ffmpeg failed if it has stopped reading, unless *cancel
  // is already true (then false: an interrupt wins over what it caused).
  bool write_frame(const std::uint8_t* pixels, const std::atomic<bool>* cancel = nullptr);

  // Ends the input, waits for ffmpeg, checks what it wrote (above), and renames the file into
  // place; returns true. When *cancel becomes true while ffmpeg finishes, ffmpeg is killed and
  // reaped, nothing is renamed, and it returns false (the destructor removes the temporary).
  // Throws OutputError with how ffmpeg failed.
  bool finish(const std::atomic<bool>* cancel = nullptr);

 private:
  [[noreturn]] void fail();
  // The raw waitpid status; nullopt when *cancel became true before ffmpeg ended (ffmpeg is then
  // killed and reaped) or by the time it was reaped.
  std::optional<int> wait_for_ffmpeg(const std::atomic<bool>* cancel = nullptr);

  // Checks a finished run: exit 0 and no message. Throws OutputError with how it failed.
  void check_run(int status);

  std::filesystem::path target_;
  std::filesystem::path ffmpeg_;
  VideoSettings settings_;
  VideoFormat format_;
  AtomicFile file_;
  // A GIF's palette and frames between its two runs (video_format.h): temporaries only, removed
  // by their destructors, and by a second interrupt (their registrations).
  std::optional<AtomicFile> palette_, frames_;
  std::optional<InterruptCleanup> palette_cleanup_, frames_cleanup_;
  std::optional<InterruptCleanup> cleanup_;
  int log_fd_ = -1;
  int pipe_fd_ = -1;  // our end of ffmpeg's standard input
  pid_t pid_ = -1;
  std::size_t frame_bytes_ = 0;
  struct sigaction old_sigpipe_ {};
};

}  // namespace ndr
