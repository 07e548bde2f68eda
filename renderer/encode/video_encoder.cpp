#include <fcntl.h>
#include <ndrender/core/error.h>
#include <ndrender/core/external_program.h>
#include <ndrender/encode/video_container.h>
#include <ndrender/encode/video_encoder.h>
#include <poll.h>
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

std::string ffmpeg_failure(int status, const std::string& log) {
  const std::string how = tool_failure("ffmpeg", status);
  const std::string message = ffmpeg_error_message(log);
  if (WIFSIGNALED(status)) return message == "no message" ? how : how + ": " + message;
  return how + ": " + message;
}

VideoEncoder::VideoEncoder(const fs::path& ffmpeg, const fs::path& target,
                           const VideoSettings& settings, const VideoStream& stream)
    : target_(target), format_(settings.format), file_(target) {
  check_video_stream(settings, stream);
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
  ::fcntl(pipe_fd_, F_SETFL, ::fcntl(pipe_fd_, F_GETFL) | O_NONBLOCK);  // our end only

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
  cleanup_.emplace(pid_, file_.temp_path());
}

VideoEncoder::~VideoEncoder() {
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait_for_ffmpeg();
  }
  cleanup_.reset();
  if (log_fd_ >= 0) ::close(log_fd_);
  sigaction(SIGPIPE, &old_sigpipe_, nullptr);
  // file_'s destructor removes the temporary unless finish() committed it.
}

std::optional<int> VideoEncoder::wait_for_ffmpeg(const std::atomic<bool>* cancel) {
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid_, &status, cancel ? WNOHANG : 0);
    if (done == pid_) break;
    if (done < 0 && errno != EINTR) break;  // not our child any more: nothing to wait for
    if (cancel && cancel->load()) {
      // An interrupt wins over a video that is still being finished: stop ffmpeg now.
      ::kill(pid_, SIGKILL);
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
      if (cleanup_) cleanup_->forget_child();
      return std::nullopt;
    }
    if (done == 0) ::usleep(10'000);  // still running: look again in 10 ms
  }
  pid_ = -1;
  if (cleanup_) cleanup_->forget_child();
  return status;
}

void VideoEncoder::fail() {
  if (pipe_fd_ >= 0) {
    ::close(pipe_fd_);
    pipe_fd_ = -1;
  }
  // It has stopped reading: let it finish its message, then say how it ended.
  const int status = pid_ > 0 ? wait_for_ffmpeg().value_or(0) : 0;
  const std::string log = read_tool_messages(log_fd_);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    throw OutputError(target_.string(),
                      "ffmpeg stopped reading frames: " + ffmpeg_error_message(log));
  }
  throw OutputError(target_.string(), ffmpeg_failure(status, log));
}

bool VideoEncoder::write_frame(const std::uint8_t* pixels, const std::atomic<bool>* cancel) {
  NDR_DCHECK(pipe_fd_ >= 0);
  std::size_t done = 0;
  while (done < frame_bytes_) {
    const ssize_t n = ::write(pipe_fd_, pixels + done, frame_bytes_ - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      // The pipe is full: ffmpeg is busy (or stuck). An interrupt is not kept waiting for it.
      if (cancel && cancel->load()) return false;
      pollfd ready{pipe_fd_, POLLOUT, 0};
      ::poll(&ready, 1, 100);
      continue;
    }
    fail();
  }
  return true;
}

bool VideoEncoder::finish(const std::atomic<bool>* cancel) {
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  const std::optional<int> status = wait_for_ffmpeg(cancel);
  if (!status) return false;
  const std::string log = read_tool_messages(log_fd_);
  if (!(WIFEXITED(*status) && WEXITSTATUS(*status) == 0)) {
    throw OutputError(target_.string(), ffmpeg_failure(*status, log));
  }
  // -v error: any message at all is an error, whatever the exit status says.
  if (log.find_first_not_of(" \t\r\n") != std::string::npos) {
    throw OutputError(target_.string(),
                      "ffmpeg reported an error and exited 0: " + ffmpeg_error_message(log));
  }
  if (const std::optional<std::string> problem = video_container_problem(file_.fd(), format_)) {
    throw OutputError(target_.string(), "ffmpeg exited 0 but the ." + extension_of(format_) +
                                            " is not whole: " + *problem);
  }
  file_.commit();
  if (cleanup_) cleanup_->forget_file();
  return true;
}

}  // namespace ndr
