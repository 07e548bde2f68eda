#include <fcntl.h>
#include <ndrender/core/external_program.h>
#include <ndrender/overlay/latex_cache.h>
#include <ndrender/overlay/latex_typesetter.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

namespace ndr {

namespace fs = std::filesystem;

namespace {

constexpr auto kToolTimeLimit = std::chrono::seconds(60);
const char* const kPackages = "texlive-latex-base and dvisvgm";

std::mutex& memory_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::shared_ptr<const LatexPaths>>& memory() {
  static std::map<std::string, std::shared_ptr<const LatexPaths>> m;
  return m;
}
std::atomic<int> runs{0};

// The key of a text in this process's memory: the tools do not change while it runs.
std::string memory_key(const std::string& text, const std::string& preamble) {
  return latex_cache_key(text, preamble, "");
}

struct Tools {
  fs::path latex, dvisvgm;
  std::string fingerprint;
};

std::string file_fingerprint(const fs::path& p) {
  std::error_code ec;
  const fs::path real = fs::canonical(p, ec);
  struct stat st {};
  if (ec || ::stat(real.c_str(), &st) != 0) return p.string();
  return real.string() + ":" + std::to_string(st.st_size) + ":" + std::to_string(st.st_mtime);
}

// The tools, or InputError at the first job naming the missing package.
Tools find_tools(const LatexJob& first) {
  const auto latex = find_program("latex", "NDRENDER_LATEX");
  const auto dvisvgm = find_program("dvisvgm", "NDRENDER_DVISVGM");
  if (!latex || !dvisvgm) {
    const std::string missing =
        !latex ? "latex (Debian package texlive-latex-base)" : "dvisvgm (Debian package dvisvgm)";
    throw InputError(first.where, first.what + " \"" + printable(first.text, 40) +
                                      "\" is LaTeX, but " + missing + " is not on PATH; expected " +
                                      kPackages + " installed, or \"latex\": false in \"overlay\"");
  }
  return {*latex, *dvisvgm, file_fingerprint(*latex) + "|" + file_fingerprint(*dvisvgm)};
}

class TempFolder {
 public:
  TempFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/ndrender-latex-XXXXXX";
    if (!::mkdtemp(pattern.data()))
      throw OutputError(pattern,
                        std::string("cannot make a folder for LaTeX: ") + std::strerror(errno));
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct ToolResult {
  int status = 0;
  bool timed_out = false;
  std::string messages;
};

// Runs argv[0] with `args` in `dir`, as the header says.
ToolResult run_tool(const std::vector<std::string>& args, const fs::path& dir) {
  const int log = ::memfd_create("ndrender-latex-log", MFD_CLOEXEC);
  if (log < 0) throw OutputError(args[0], std::string("cannot log: ") + std::strerror(errno));
  const char* path_env = std::getenv("PATH");
  const std::vector<std::string> env_strings = {
      std::string("PATH=") + (path_env ? path_env : "/usr/bin:/bin"),
      "HOME=" + dir.string(),
      "openin_any=p",
      "openout_any=p",
      "max_print_line=1000",
      "LC_ALL=C"};
  std::vector<char*> argv, envp;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const std::string& e : env_strings) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log, 1);
  posix_spawn_file_actions_adddup2(&actions, log, 2);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = 0;
  const int spawn_error =
      posix_spawn(&pid, args[0].c_str(), &actions, &attributes, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ToolResult r;
  if (spawn_error != 0) {
    ::close(log);
    throw OutputError(args[0], std::string("cannot start: ") + std::strerror(spawn_error));
  }
  const auto deadline = std::chrono::steady_clock::now() + kToolTimeLimit;
  for (;;) {
    const pid_t done = ::waitpid(pid, &r.status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
      }
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.messages = read_tool_messages(log);
  ::close(log);
  return r;
}

std::string document(const std::vector<const LatexJob*>& jobs, const std::string& preamble) {
  std::string doc = "\\documentclass{article}\n\\usepackage{amsmath}\n" + preamble +
                    "\n\\pagestyle{empty}\n\\begin{document}\n";
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const std::string n = std::to_string(i);
    doc += "\\typeout{NDR-BEGIN:" + n + "}\\setbox0\\hbox{" + jobs[i]->text +
           "}\\typeout{NDR-BOX:" + n + ":\\the\\wd0,\\the\\ht0,\\the\\dp0}\\shipout\\box0\n";
  }
  return doc + "\\end{document}\n";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Box {
  double width = 0, height = 0, depth = 0;
  bool found = false;
};

// The boxes the log states, and the text it was typesetting at its first "!" line.
struct LogReading {
  std::vector<Box> boxes;
  std::string error;    // the first line starting with "!"
  std::string context;  // the text up to the error, from the "l.<line>" line after it
  std::size_t error_job = 0;
};

LogReading read_log(const std::string& log, std::size_t jobs) {
  LogReading r;
  r.boxes.resize(jobs);
  std::istringstream lines(log);
  std::string line;
  std::size_t current = 0;
  while (std::getline(lines, line)) {
    unsigned long i = 0;
    double w = 0, h = 0, d = 0;
    if (std::sscanf(line.c_str(), "NDR-BEGIN:%lu", &i) == 1) current = i;
    if (std::sscanf(line.c_str(), "NDR-BOX:%lu:%lfpt,%lfpt,%lfpt", &i, &w, &h, &d) == 4 && i < jobs)
      r.boxes[i] = {w, h, d, true};
    if (r.error.empty() && !line.empty() && line[0] == '!') {
      r.error = line;
      r.error_job = current < jobs ? current : 0;
    } else if (!r.error.empty() && r.context.empty() && line.rfind("l.", 0) == 0) {
      // "l.7 \typeout{NDR-BEGIN:0}\setbox0\hbox{$\foo": the text up to where TeX stopped.
      const std::size_t box = line.find("\\hbox{");
      r.context = box == std::string::npos ? line : line.substr(box + 6);
    }
  }
  return r;
}

// dvisvgm's page files "p<number>.svg" (it pads the numbers to the count's width), by number.
std::map<std::size_t, fs::path> page_files(const fs::path& dir) {
  std::map<std::size_t, fs::path> pages;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 6 || name[0] != 'p' || e.path().extension() != ".svg") continue;
    pages[std::strtoul(name.c_str() + 1, nullptr, 10)] = e.path();
  }
  return pages;
}

void typeset_missing(const std::vector<const LatexJob*>& jobs, const std::vector<std::string>& keys,
                     const std::string& preamble, const Tools& tools) {
  // keys: the disk cache's
  const TempFolder folder;
  std::ofstream(folder.path() / "doc.tex") << document(jobs, preamble);
  ++runs;
  const ToolResult latex = run_tool({tools.latex.string(), "-interaction=nonstopmode",
                                     "-halt-on-error", "-no-shell-escape", "doc.tex"},
                                    folder.path());
  const LogReading log = read_log(read_file(folder.path() / "doc.log"), jobs.size());
  if (!log.error.empty()) {
    const LatexJob& job = *jobs[log.error_job];
    throw InputError(job.where, job.what + " \"" + printable(job.text, 40) +
                                    "\": LaTeX stops with \"" + printable(log.error, 120) +
                                    "\" after \"" + printable(log.context, 60) +
                                    "\"; expected LaTeX that typesets");
  }
  if (latex.timed_out || latex.status != 0)
    throw OutputError(
        "latex", latex.timed_out ? "took longer than 60 s" : tool_failure("latex", latex.status));
  const ToolResult svg = run_tool(
      {tools.dvisvgm.string(), "--no-fonts", "--page=1-", "--bbox=min", "-o", "p%p.svg", "doc.dvi"},
      folder.path());
  if (svg.timed_out || svg.status != 0)
    throw OutputError(
        "dvisvgm", svg.timed_out ? "took longer than 60 s" : tool_failure("dvisvgm", svg.status));
  const auto pages = page_files(folder.path());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Box& b = log.boxes[i];
    const auto page = pages.find(i + 1);
    if (!b.found || page == pages.end())
      throw OutputError("latex", "typeset no page for " + jobs[i]->what);
    const std::string text = read_file(page->second);
    auto paths = parse_latex_svg(text, b.width, b.height, b.depth);
    if (!paths)
      throw OutputError("dvisvgm",
                        "wrote an SVG for " + jobs[i]->what + " that is not the outlines of text");
    write_latex_cache(keys[i], b.width, b.height, b.depth, text);
    const std::lock_guard lock(memory_mutex());
    memory()[memory_key(jobs[i]->text, preamble)] =
        std::make_shared<const LatexPaths>(std::move(*paths));
  }
}

}  // namespace

void typeset_latex(const std::vector<LatexJob>& jobs, const std::string& preamble) {
  if (jobs.empty()) return;
  const Tools tools = find_tools(jobs.front());
  std::vector<const LatexJob*> missing;
  std::vector<std::string> keys;
  for (const LatexJob& job : jobs) {
    {
      const std::lock_guard lock(memory_mutex());
      if (memory().count(memory_key(job.text, preamble))) continue;
    }
    const std::string key = latex_cache_key(job.text, preamble, tools.fingerprint);
    if (auto cached = read_latex_cache(key)) {
      const std::lock_guard lock(memory_mutex());
      memory()[memory_key(job.text, preamble)] =
          std::make_shared<const LatexPaths>(std::move(*cached));
      continue;
    }
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    missing.push_back(&job);
    keys.push_back(key);
  }
  if (!missing.empty()) typeset_missing(missing, keys, preamble, tools);
}

std::shared_ptr<const LatexPaths> latex_paths(const LatexJob& job, const std::string& preamble) {
  const std::string key = memory_key(job.text, preamble);
  {
    const std::lock_guard lock(memory_mutex());
    if (const auto it = memory().find(key); it != memory().end()) return it->second;
  }
  typeset_latex({job}, preamble);
  const std::lock_guard lock(memory_mutex());
  return memory().at(key);
}

int latex_runs() { return runs.load(); }

void forget_typeset_texts() {
  const std::lock_guard lock(memory_mutex());
  memory().clear();
}

}  // namespace ndr
