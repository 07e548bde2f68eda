#include <fcntl.h>
#include <ndrender/core/error.h>
#include <ndrender/core/external_program.h>
#include <ndrender/encode/video_encoder.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <vector>

extern char** environ;

namespace ndr {

namespace fs = std::filesystem;

namespace {

// The descriptor ffmpeg writes the file to: /proc/self/fd/3 in the child.
constexpr int kOutputFd = 3;

}  // namespace

std::optional<fs::path> find_ffmpeg() { return find_program("ffmpeg", "NDRENDER_FFMPEG"); }

fs::path require_ffmpeg(const std::string& option) {
  return require_program("ffmpeg", "NDRENDER_FFMPEG", option,
                         "apt-get install -y --no-install-recommends ffmpeg");
}

std::string ffmpeg_error_message(const std::string& log) {
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) return line;
  }
  return "no message";
}

VideoEncoder::VideoEncoder(const fs::path& ffmpeg, const fs::path& target,
                           const VideoSettings& settings, const VideoStream& stream)
    : target_(target), file_(target) {
  frame_bytes_ = std::size_t(stream.width) * std::size_t(stream.height) *
                 std::size_t(raw_bytes_per_pixel(settings.format));
  log_fd_ = ::memfd_create("ndrender-ffmpeg-log", MFD_CLOEXEC);
  if (log_fd_ < 0)
    throw OutputError(target.string(),
                      std::string("cannot create ffmpeg's log: ") + std::strerror(errno));
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    ::close(log_fd_);
    throw OutputError(target.string(),
                      std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  pipe_fd_ = fds[1];

  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &old_sigpipe_);

  std::vector<std::string> args = ffmpeg_arguments(settings, stream, "file:/proc/self/fd/3");
  args.insert(args.begin(), ffmpeg.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd_, 2);
  posix_spawn_file_actions_adddup2(&actions, file_.fd(), kOutputFd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);  // ignored here, default in ffmpeg
  posix_spawnattr_setsigdefault(&attr, &defaults);
  // ffmpeg in its own process group: a terminal's Ctrl-C goes to ndrender only, which then stops
  // feeding frames and kills ffmpeg itself (no half-written video survives either way).
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  const int spawn_error = posix_spawn(&pid_, ffmpeg.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (spawn_error != 0) {
    pid_ = -1;
    ::close(pipe_fd_);
    pipe_fd_ = -1;
    ::close(log_fd_);
    log_fd_ = -1;
    sigaction(SIGPIPE, &old_sigpipe_, nullptr);
    throw OutputError(target.string(), "cannot start " + printable(ffmpeg.string()) + ": " +
                                           std::strerror(spawn_error));
  }
}

VideoEncoder::~VideoEncoder() {
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait_for_ffmpeg();
  }
  if (log_fd_ >= 0) ::close(log_fd_);
  sigaction(SIGPIPE, &old_sigpipe_, nullptr);
  // file_'s destructor removes the temporary unless finish() committed it.
}

int VideoEncoder::wait_for_ffmpeg() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return status;
}

void VideoEncoder::fail(const std::string& what) {
  if (pipe_fd_ >= 0) {
    ::close(pipe_fd_);
    pipe_fd_ = -1;
  }
  if (pid_ > 0) wait_for_ffmpeg();  // it has stopped reading: let it finish its message
  throw OutputError(target_.string(),
                    what + ": " + ffmpeg_error_message(read_tool_messages(log_fd_)));
}

void VideoEncoder::write_frame(const std::uint8_t* pixels) {
  NDR_DCHECK(pipe_fd_ >= 0);
  std::size_t done = 0;
  while (done < frame_bytes_) {
    const ssize_t n = ::write(pipe_fd_, pixels + done, frame_bytes_ - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("ffmpeg failed");
    done += static_cast<std::size_t>(n);
  }
}

void VideoEncoder::finish() {
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  const int status = wait_for_ffmpeg();
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
    const std::string why = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    throw OutputError(target_.string(), "ffmpeg failed (" + why + "): " +
                                            ffmpeg_error_message(read_tool_messages(log_fd_)));
  }
  file_.commit();
}

}  // namespace ndr
