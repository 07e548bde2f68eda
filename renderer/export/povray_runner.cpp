#include <fcntl.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/core/external_program.h>
#include <ndrender/core/parallel_for.h>
#include <ndrender/export/povray_runner.h>
#include <ndrender/output/frame_files.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

extern char** environ;

namespace ndr {
namespace fs = std::filesystem;

namespace {

struct Outcome {
  bool ok = true;
  std::string message;
};

// An anonymous in-memory file for povray's messages: nothing named on disk that a planted symlink
// could redirect, and nothing to clean up.
class MessageLog {
 public:
  MessageLog() : fd_(::memfd_create("ndrender-povray-log", MFD_CLOEXEC)) {
    if (fd_ < 0)
      throw OutputError("povray", std::string("cannot create its log: ") + std::strerror(errno));
  }
  ~MessageLog() { ::close(fd_); }
  MessageLog(const MessageLog&) = delete;
  MessageLog& operator=(const MessageLog&) = delete;
  int fd() const { return fd_; }

 private:
  int fd_;
};

// povray writes the PNG to its standard output (+O-), which is the AtomicFile's descriptor: the
// image never goes through a name in the output folder, and its messages go to a MessageLog.
Outcome render_one(const fs::path& povray, const PovrayJob& job, const PovrayOptions& o,
                   int threads) {
  AtomicFile png(job.png);  // throws OutputError for a missing or unwritable folder
  const MessageLog log;
  const fs::path dir = job.png.parent_path().empty() ? fs::path(".") : job.png.parent_path();
  const std::string in = "+I" + fs::absolute(job.pov).string();
  const std::string w = "+W" + std::to_string(o.width), h = "+H" + std::to_string(o.height);
  const std::string wt = "+WT" + std::to_string(threads);
  std::vector<std::string> args{povray.string(), in, "+O-", w, h, "-D", "-V"};
  args.insert(args.end(), o.quality.begin(), o.quality.end());
  args.push_back("+FN");
  args.push_back(wt);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, png.fd(), 1);
  posix_spawn_file_actions_adddup2(&actions, log.fd(), 2);
  // Run in the output folder: POV-Ray's "restricted" file-I/O security allows the working folder.
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  pid_t pid = 0;
  const int spawn_error =
      posix_spawn(&pid, povray.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    return {false, "cannot start " + povray.string() + ": " + std::strerror(spawn_error)};
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool exited_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!exited_ok) {
    return {false, tool_failure("povray", status) + ": " +
                       povray_error_message(read_tool_messages(log.fd()))};
  }
  // povray may not notice a failed write to its standard output (a full disk): the PNG counts
  // only when it decodes completely, read back through the descriptor's own inode.
  const FrameReport written =
      check_frame("/proc/self/fd/" + std::to_string(png.fd()), {o.width, o.height, 8, 0});
  if (!written.complete()) {
    return {false, "povray's PNG " + written.describe() + " (a full disk?)"};
  }
  png.commit();
  return {};
}

}  // namespace

std::optional<fs::path> find_povray() { return find_program("povray", "NDRENDER_POVRAY"); }

std::string povray_error_message(const std::string& log) {
  std::vector<std::string> hits;
  std::string last;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    // The per-run "cannot open the user configuration file" note is harmless noise.
    if (line.find("user configuration file") != std::string::npos) continue;
    last = line;
    if (line.find("rror") != std::string::npos && hits.size() < 3) hits.push_back(line);
  }
  if (hits.empty()) return last.empty() ? "no message" : last;
  std::string msg;
  for (const auto& h : hits) msg += (msg.empty() ? "" : "; ") + h;
  return msg;
}

void run_povray(const std::vector<PovrayJob>& jobs, const PovrayOptions& options) {
  const fs::path povray =
      require_program("povray", "NDRENDER_POVRAY", "--render", "apt-get install povray");
  if (jobs.empty()) return;
  const int cores = hardware_threads();
  const int parallel =
      std::clamp(options.parallel > 0 ? options.parallel : cores, 1, static_cast<int>(jobs.size()));
  // Cores left idle by too few frames go to POV-Ray's own threads.
  const int threads = std::max(1, cores / parallel);

  // A frame povray fails is recorded in its outcome, and the others still run; an exception (a
  // folder that cannot be written) stops the jobs not started yet and is rethrown.
  std::vector<Outcome> outcomes(jobs.size());
  parallel_for(jobs.size(), parallel, nullptr, [&](std::size_t i, int) {
    outcomes[i] = render_one(povray, jobs[i], options, threads);
  });

  std::size_t failed = 0, first = jobs.size();
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (!outcomes[i].ok) {
      ++failed;
      if (first == jobs.size() || jobs[i].frame < jobs[first].frame) first = i;
    }
  }
  if (failed > 0) {
    std::string msg = "frame " + std::to_string(jobs[first].frame) + ": " + outcomes[first].message;
    if (failed > 1) msg += " (" + std::to_string(failed - 1) + " more frames failed)";
    throw OutputError(jobs[first].pov.string(), msg);
  }
}

}  // namespace ndr
