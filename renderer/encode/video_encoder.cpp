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

// The first of the descriptors ffmpeg's files are handed to it as: /proc/self/fd/3 in the child.
constexpr int kFirstFileFd = 3;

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

namespace {

// A descriptor of ours copied to 64 or above (close-on-exec), so that none of the copies is a
// descriptor the child's dup2s below overwrite before they read it (those are 0 … 2 + files).
int high_copy(int fd) { return ::fcntl(fd, F_DUPFD_CLOEXEC, 64); }

// Starts ffmpeg with `args` (after the program's name): standard input from `input` (−1:
// /dev/null), standard output to /dev/null, standard error to `log`, and files[i] as descriptor
// 3 + i (opened by ffmpeg as /proc/self/fd/3 …). In its own process group, so that a terminal's
// Ctrl-C goes to ndrender only, which then stops feeding frames and kills ffmpeg itself; SIGPIPE
// at its default there. Throws OutputError naming `target`.
pid_t spawn_ffmpeg(const fs::path& ffmpeg, std::vector<std::string> args, int input, int log,
                   const std::vector<int>& files, const fs::path& target) {
  args.insert(args.begin(), ffmpeg.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::vector<int> copies;
  for (int fd : files) copies.push_back(high_copy(fd));
  const int input_copy = input >= 0 ? high_copy(input) : -1;
  const int log_copy = high_copy(log);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (input_copy >= 0) {
    posix_spawn_file_actions_adddup2(&actions, input_copy, 0);
  } else {
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_copy, 2);
  for (std::size_t k = 0; k < copies.size(); ++k) {
    posix_spawn_file_actions_adddup2(&actions, copies[k], kFirstFileFd + static_cast<int>(k));
  }
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);  // ignored here, default in ffmpeg
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  pid_t pid = -1;
  bool copied = log_copy >= 0 && (input < 0 || input_copy >= 0);
  for (int fd : copies) copied = copied && fd >= 0;
  const int spawn_error =
      copied ? posix_spawn(&pid, ffmpeg.c_str(), &actions, &attr, argv.data(), environ) : errno;
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  for (int fd : copies) {
    if (fd >= 0) ::close(fd);
  }
  if (input_copy >= 0) ::close(input_copy);
  if (log_copy >= 0) ::close(log_copy);
  if (spawn_error != 0) {
    throw OutputError(target.string(), "cannot start " + printable(ffmpeg.string()) + ": " +
                                           std::strerror(spawn_error));
  }
  return pid;
}

// The name ffmpeg opens descriptor 3 + k by.
std::string file_fd_name(int k) { return "file:/proc/self/fd/" + std::to_string(kFirstFileFd + k); }

}  // namespace

VideoEncoder::VideoEncoder(const fs::path& ffmpeg, const fs::path& target,
                           const VideoSettings& settings, const VideoStream& stream)
    : target_(target),
      ffmpeg_(ffmpeg),
      settings_(settings),
      format_(settings.format),
      file_(target) {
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

  try {
    std::vector<std::string> args;
    std::vector<int> files;
    if (settings.format == VideoFormat::kGif) {
      const std::vector<fs::path> intermediates = gif_intermediates(target);
      palette_.emplace(intermediates[0]);
      frames_.emplace(intermediates[1]);
      palette_cleanup_.emplace(-1, palette_->temp_path());
      frames_cleanup_.emplace(-1, frames_->temp_path());
      // Descriptor 3 is the video in every run (the first does not write it).
      args = gif_palette_arguments(settings, stream, file_fd_name(2), file_fd_name(1));
      files = {file_.fd(), frames_->fd(), palette_->fd()};
    } else {
      args = ffmpeg_arguments(settings, stream, file_fd_name(0));
      files = {file_.fd()};
    }
    pid_ = spawn_ffmpeg(ffmpeg, std::move(args), fds[0], log_fd_, files, target);
  } catch (...) {
    ::close(fds[0]);
    ::close(pipe_fd_);
    pipe_fd_ = -1;
    ::close(log_fd_);
    log_fd_ = -1;
    sigaction(SIGPIPE, &old_sigpipe_, nullptr);
    throw;
  }
  ::close(fds[0]);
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
  // Ended, but an interrupt came meanwhile: the interrupt is what the user asked about (a second
  // one may have killed ffmpeg from its handler, just before it ends the process).
  if (cancel && cancel->load()) return std::nullopt;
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
    // ffmpeg has gone, but an interrupt came first (a second one kills ffmpeg in its handler, an
    // instant before the process ends by the signal): report the interrupt, not ffmpeg's death.
    if (cancel && cancel->load()) return false;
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

void VideoEncoder::check_run(int status) {
  const std::string log = read_tool_messages(log_fd_);
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
    throw OutputError(target_.string(), ffmpeg_failure(status, log));
  }
  // -v error: any message at all is an error, whatever the exit status says.
  if (log.find_first_not_of(" \t\r\n") != std::string::npos) {
    throw OutputError(target_.string(),
                      "ffmpeg reported an error and exited 0: " + ffmpeg_error_message(log));
  }
}

bool VideoEncoder::finish(const std::atomic<bool>* cancel) {
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  std::optional<int> status = wait_for_ffmpeg(cancel);
  if (!status) return false;
  check_run(*status);
  if (settings_.format == VideoFormat::kGif) {
    // The second run: the frames and their palette into the GIF.
    pid_ = spawn_ffmpeg(
        ffmpeg_, gif_encode_arguments(settings_, file_fd_name(1), file_fd_name(2), file_fd_name(0)),
        -1, log_fd_, {file_.fd(), frames_->fd(), palette_->fd()}, target_);
    cleanup_.emplace(pid_, file_.temp_path());
    status = wait_for_ffmpeg(cancel);
    if (!status) return false;
    check_run(*status);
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
