// Videos and other single outputs under hostile conditions, through the ndrender executable:
//  - a full disk (a small tmpfs) while ffmpeg writes a video: exit 3, one line, no file under
//    the video's name and no temporary, for every format and for a disk that fills while ffmpeg
//    writes its trailer (where ffmpeg itself exits 0);
//  - an ffmpeg that exits 0 with a file that is not whole, or that is killed: refused, naming how;
//  - interrupts: SIGINT while ffmpeg finishes the video, while it does not read, and a second
//    SIGINT: exit 130 (or death by the signal), ffmpeg gone, no temporary, no "wrote …"; SIGKILL
//    leaves a temporary that `frames --clean` removes;
//  - a read-only folder says so; output names of up to 255 bytes are written; a folder at the
//    video's name is refused before any frame is rendered.
// The stand-ins for ffmpeg are small shell scripts (NDRENDER_FFMPEG) written by each test; the
// real one is Debian's (the tests that need it skip without it).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <ndrender/encode/video_encoder.h>
#include <ndrender/output/frame_files.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "output/output_faults.h"

extern char** environ;

namespace ndr {
namespace {

namespace fs = std::filesystem;
using namespace ndr::test;
using namespace std::chrono_literals;

// An executable shell script `body` at dir/name.
fs::path script(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path path = dir / name;
  std::ofstream(path) << "#!/bin/sh\n" << body;
  fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  return path;
}

// Writes its pid to $NDR_FAKE_PID (atomically, so a reader never sees half).
const char* kRecordPid =
    "echo $$ >\"$NDR_FAKE_PID.tmp\" && mv \"$NDR_FAKE_PID.tmp\" \"$NDR_FAKE_PID\"\n";

// A stand-in for ffmpeg that reads every frame (then touches $NDR_FAKE_PID.eof) and, like ffmpeg
// writing a long video's index, takes a minute to finish (the same process: exec).
fs::path finishing_slowly(const fs::path& dir) {
  return script(
      dir, "finishing_ffmpeg.sh",
      std::string(kRecordPid) + "cat >/dev/null\n: >\"$NDR_FAKE_PID.eof\"\nexec sleep 60\n");
}
// One that never reads its input.
fs::path never_reading(const fs::path& dir) {
  return script(dir, "stuck_ffmpeg.sh", std::string(kRecordPid) + "exec sleep 60\n");
}

// A process's state letter from /proc/<pid>/stat ('Z': a zombie), or 0 when it is gone.
char process_state(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() ? 0 : text[close + 2];
}
bool alive(pid_t pid) {
  const char state = process_state(pid);
  return state != 0 && state != 'Z';
}

// ndrender started in the background, its output in a file, so that a test can signal it.
class Background {
 public:
  Background(const std::string& args, const std::vector<std::string>& env) {
    log_ = output_faults_scratch("background_" + std::to_string(::getpid())) / "log";
    std::vector<std::string> argv_text{
        "/bin/sh", "-c",
        "exec '" + std::string(NDRENDER_EXE) + "' " + args + " >'" + log_.string() + "' 2>&1"};
    std::vector<std::string> env_text;
    for (char** e = environ; *e; ++e) env_text.emplace_back(*e);
    env_text.insert(env_text.end(), env.begin(), env.end());
    std::vector<char*> argv, envp;
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (auto& e : env_text) envp.push_back(e.data());
    envp.push_back(nullptr);
    EXPECT_EQ(::posix_spawn(&pid_, "/bin/sh", nullptr, nullptr, argv.data(), envp.data()), 0);
  }
  ~Background() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

  void signal(int number) const { ::kill(pid_, number); }
  // The raw status, or nullopt when it is still running after `limit`.
  std::optional<int> wait(std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return status;
      }
      std::this_thread::sleep_for(10ms);
    }
    return std::nullopt;
  }
  std::string output() const { return bytes_of(log_); }

 private:
  pid_t pid_ = -1;
  fs::path log_;
};

// The pid a stand-in recorded in `file`, waiting up to `limit` for it.
std::optional<pid_t> recorded_pid(const fs::path& file, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    std::ifstream in(file);
    pid_t pid = 0;
    if (in >> pid && pid > 0) return pid;
    std::this_thread::sleep_for(10ms);
  }
  return std::nullopt;
}

// Ends a stand-in a failed test left running (a process this test started).
struct KillAtEnd {
  std::optional<pid_t> pid;
  ~KillAtEnd() {
    if (pid && alive(*pid)) ::kill(*pid, SIGKILL);
  }
};

std::string video_args(const fs::path& video, const std::string& extra = "") {
  return "render '" + kScene + "' --video '" + video.string() + "' -q --width " +
         std::to_string(kWidth) + " --height " + std::to_string(kHeight) + " " + extra;
}

std::size_t lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

class FullDiskVideo : public testing::TestWithParam<std::string> {};

TEST_P(FullDiskVideo, FailsWithExit3OneLineAndLeavesNoFile) {
  if (!find_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string& extension = GetParam();
  const fs::path clean = output_faults_scratch("video_clean_" + extension);
  const CommandRun made = ndrender(video_args(clean / ("v." + extension)));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const std::size_t size = fs::file_size(clean / ("v." + extension));
  // Half of what it needs (ffmpeg fails while writing frames), and all but 8 KiB (it fails while
  // writing its trailer, where ffmpeg 5 logs the error and exits 0).
  for (const std::size_t room : {size / 2, size > 12288 ? size - 8192 : size / 2}) {
    Tmpfs disk(room);
    NDR_MOUNT_OR_SKIP(disk);
    const fs::path video = disk.dir() / ("v." + extension);
    const CommandRun run = ndrender(video_args(video));
    EXPECT_EQ(run.exit_code, 3) << room << " bytes: " << run.output;
    EXPECT_EQ(run.output.rfind("ndrender: error: " + video.string() + ": ", 0), 0u) << run.output;
    EXPECT_EQ(lines(run.output), 1u) << run.output;
    EXPECT_TRUE(names_in(disk.dir()).empty()) << room << " bytes: a file was left";
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, FullDiskVideo, testing::Values("mp4", "webm", "mov", "gif"));

TEST(FfmpegFailures, AVideoThatIsNotWholeIsRefusedThoughFfmpegExited0) {
  const auto ffmpeg = find_ffmpeg();
  if (!ffmpeg) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = output_faults_scratch("not_whole");
  // The real ffmpeg, then the file cut to 2000 bytes, and a silent exit 0.
  const fs::path cutting =
      script(dir, "cutting_ffmpeg.sh",
             "'" + ffmpeg->string() + "' \"$@\" || exit $?\n" + "truncate -s 2000 /dev/fd/3\n");
  for (const std::string extension : {"mp4", "webm", "mov", "gif"}) {
    const fs::path video = dir / ("v." + extension);
    const std::string env = "NDRENDER_FFMPEG='" + cutting.string() + "' ";
    const int status = std::system((env + "'" + NDRENDER_EXE + "' " + video_args(video) + " >'" +
                                    (dir / "log").string() + "' 2>&1")
                                       .c_str());
    const std::string log = bytes_of(dir / "log");
    EXPECT_EQ(WEXITSTATUS(status), 3) << log;
    EXPECT_EQ(log.rfind("ndrender: error: " + video.string() + ": ffmpeg exited 0 but the ." +
                            extension + " is not whole: ",
                        0),
              0u)
        << log;
    EXPECT_EQ(lines(log), 1u) << log;
    EXPECT_FALSE(fs::exists(video));
  }
}

TEST(FfmpegFailures, AKilledFfmpegIsNamedWithItsSignal) {
  const fs::path dir = output_faults_scratch("killed");
  const fs::path killed = script(dir, "killed_ffmpeg.sh", "head -c 1000 >/dev/null\nkill -9 $$\n");
  const int status =
      std::system(("NDRENDER_FFMPEG='" + killed.string() + "' '" + NDRENDER_EXE + "' " +
                   video_args(dir / "v.mp4") + " >'" + (dir / "log").string() + "' 2>&1")
                      .c_str());
  const std::string log = bytes_of(dir / "log");
  EXPECT_EQ(WEXITSTATUS(status), 3) << log;
  EXPECT_EQ(log, "ndrender: error: " + (dir / "v.mp4").string() +
                     ": ffmpeg was killed by signal 9 (Killed)\n");
}

TEST(VideoInterrupts, SigintWhileFfmpegFinishesStopsItAndExits130) {
  const fs::path dir = output_faults_scratch("int_finishing");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  Background run(video_args(out / "v.mp4"), {"NDRENDER_FFMPEG=" + finishing_slowly(dir).string(),
                                             "NDR_FAKE_PID=" + (dir / "pid").string()});
  KillAtEnd fake{recorded_pid(dir / "pid", 20s)};
  ASSERT_TRUE(fake.pid) << run.output();
  for (int i = 0; i < 2000 && !fs::exists(dir / "pid.eof"); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(fs::exists(dir / "pid.eof")) << "the stand-in never got every frame";
  std::this_thread::sleep_for(200ms);  // ndrender waits for ffmpeg to finish
  run.signal(SIGINT);
  const std::optional<int> status = run.wait(5s);
  ASSERT_TRUE(status) << "ndrender kept waiting for ffmpeg after SIGINT";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 130) << *status;
  EXPECT_EQ(run.output(), "ndrender: interrupted: no video written\n");
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(alive(*fake.pid)) << "ffmpeg was left running";
  EXPECT_TRUE(names_in(out).empty()) << "a file or temporary was left";
}

TEST(VideoInterrupts, SigintWhileFfmpegDoesNotReadStopsItAndExits130) {
  const fs::path dir = output_faults_scratch("int_stuck");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  Background run(video_args(out / "v.mp4"), {"NDRENDER_FFMPEG=" + never_reading(dir).string(),
                                             "NDR_FAKE_PID=" + (dir / "pid").string()});
  KillAtEnd fake{recorded_pid(dir / "pid", 20s)};
  ASSERT_TRUE(fake.pid) << run.output();
  std::this_thread::sleep_for(500ms);  // the pipe fills; every worker waits
  run.signal(SIGINT);
  const std::optional<int> status = run.wait(5s);
  ASSERT_TRUE(status) << "ndrender kept waiting for a stuck ffmpeg after SIGINT";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 130) << *status;
  EXPECT_EQ(run.output(), "ndrender: interrupted: no video written\n");
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(alive(*fake.pid)) << "ffmpeg was left running";
  EXPECT_TRUE(names_in(out).empty()) << "a file or temporary was left";
}

TEST(VideoInterrupts, ASecondSigintKillsFfmpegAndRemovesTheTemporaryToo) {
  const fs::path dir = output_faults_scratch("int_twice");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // The 120-cell's cells at 1920×1080 on one thread, about 0.5 s a frame: the first SIGINT waits
  // for the frame in flight, and the second comes while it does. The stand-in reads and then
  // finishes for a minute, as ffmpeg would once its input ends (the case that left an orphan).
  const std::string args = "render '" + std::string(NDRENDER_SOURCE_DIR) +
                           "/scenes/cell120_cells.json' --video '" + (out / "v.mp4").string() +
                           "' -q --width 1920 --height 1080 --threads 1";
  Background run(args, {"NDRENDER_FFMPEG=" + finishing_slowly(dir).string(),
                        "NDR_FAKE_PID=" + (dir / "pid").string()});
  KillAtEnd fake{recorded_pid(dir / "pid", 20s)};
  ASSERT_TRUE(fake.pid) << run.output();
  std::this_thread::sleep_for(300ms);  // a frame in flight
  ASSERT_EQ(names_in(out).size(), 1u) << "no temporary: " << run.output();
  run.signal(SIGINT);
  std::this_thread::sleep_for(5ms);
  run.signal(SIGINT);
  const std::optional<int> status = run.wait(10s);
  ASSERT_TRUE(status) << run.output();
  // Killed by the second SIGINT; or, if the frame in flight ended within those 5 ms, stopped by
  // the first (exit 130). Either way nothing may be left.
  const bool second = WIFSIGNALED(*status) && WTERMSIG(*status) == SIGINT;
  EXPECT_TRUE(second || (WIFEXITED(*status) && WEXITSTATUS(*status) == 130))
      << *status << ": " << run.output();
  if (!second) std::printf("note: the first SIGINT ended the render before the second came\n");
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(alive(*fake.pid)) << "ffmpeg was left running as an orphan";
  EXPECT_TRUE(names_in(out).empty()) << "the temporary was left";
}

// A SIGKILL leaves the video's temporaries (a GIF's: its own, its palette's and its frames', the
// two runs' intermediates), which `frames --clean` removes, named by --video or by the folder.
class SigkillVideo : public testing::TestWithParam<std::string> {};

TEST_P(SigkillVideo, LeavesTemporariesThatFramesCleanRemoves) {
  const std::string& extension = GetParam();
  const std::size_t temporaries = extension == "gif" ? 3 : 1;
  const fs::path dir = output_faults_scratch("sigkill_" + extension);
  const fs::path out = dir / "out";
  const fs::path video = out / ("v." + extension);
  fs::create_directories(out);
  for (const bool named : {true, false}) {
    Background run(video_args(video), {"NDRENDER_FFMPEG=" + finishing_slowly(dir).string(),
                                       "NDR_FAKE_PID=" + (dir / "pid").string()});
    KillAtEnd fake{recorded_pid(dir / "pid", 20s)};
    ASSERT_TRUE(fake.pid) << run.output();
    run.signal(SIGKILL);
    ASSERT_TRUE(run.wait(5s));
    ::kill(*fake.pid, SIGKILL);
    fs::remove(dir / "pid");
    fs::remove(dir / "pid.eof");
    const std::vector<std::string> left = names_in(out);
    ASSERT_EQ(left.size(), temporaries);
    for (const std::string& name : left) EXPECT_EQ(name.rfind(".v.", 0), 0u) << name;
    // `frames --clean` with --video FILE, or for the folder the video is in.
    const std::string clean =
        "frames '" + kScene + "' --clean " +
        (named ? "-o '" + (dir / "frames").string() + "' --video '" + video.string() + "'"
               : "-o '" + out.string() + "'");
    const CommandRun cleaned = ndrender(clean);
    EXPECT_EQ(cleaned.exit_code, 0) << cleaned.output;
    std::string expected;
    for (const std::string& name : left)
      expected += "removed stale temporary " + (out / name).string() + "\n";
    EXPECT_EQ(cleaned.output, expected);
    EXPECT_TRUE(names_in(out).empty()) << cleaned.output;
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, SigkillVideo, testing::Values("mp4", "gif"));

// The largest resident set of the ffmpeg runs that made a GIF of `frames` frames at 320 × 240
// (a Python stand-in runs the real ffmpeg and records its children's ru_maxrss, in KiB).
long gif_ffmpeg_peak_kib(const fs::path& dir, const fs::path& ffmpeg, int frames) {
  const fs::path log = dir / ("rss_" + std::to_string(frames));
  const fs::path scene = dir / ("scene_" + std::to_string(frames) + ".json");
  // Every frame alike, so that the colours paletteuse looks up (and caches) are the same few
  // whatever the count: only holding frames could make the runs grow.
  std::ofstream(scene) << R"({"dim": 4, "animation": {"frames": )" << frames
                       << R"(, "fps": 25}, "image": {"width": 320, "height": 240},
    "objects": [{"shape": "hypercube", "keys": [{"frame": 0, "rotations": [[0, 3, 30]]}]}]})";
  const fs::path wrapper = dir / "rss_ffmpeg.py";
  std::ofstream(wrapper)
      << "#!/usr/bin/env python3\n"
         "import os, resource, subprocess, sys\n"
         "fds = [fd for fd in (3, 4, 5) if os.path.exists('/proc/self/fd/%d' % fd)]\n"
         "r = subprocess.run(['"
      << ffmpeg.string()
      << "'] + sys.argv[1:], pass_fds=fds)\n"
         "with open(os.environ['NDR_RSS_LOG'], 'a') as f:\n"
         "    f.write('%d\\n' % resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n"
         "sys.exit(r.returncode)\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  fs::remove(log);
  const std::string command = "NDR_RSS_LOG='" + log.string() + "' NDRENDER_FFMPEG='" +
                              wrapper.string() + "' '" + NDRENDER_EXE + "' render '" +
                              scene.string() + "' -q --video '" + (dir / "v.gif").string() +
                              "' >'" + (dir / "out").string() + "' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 0) << bytes_of(dir / "out");
  long peak = 0;
  std::ifstream in(log);
  for (long kib; in >> kib;) peak = std::max(peak, kib);
  return peak;
}

TEST(VideoMemory, AGifsFfmpegRunsDoNotGrowWithTheFrameCount) {
  const auto ffmpeg = find_ffmpeg();
  if (!ffmpeg) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = output_faults_scratch("gif_memory");
  const long few = gif_ffmpeg_peak_kib(dir, *ffmpeg, 25);
  const long many = gif_ffmpeg_peak_kib(dir, *ffmpeg, 250);
  ASSERT_GT(few, 0);
  // One filter graph holding every frame until the palette is made grows by about 300 KiB a
  // frame here (320 × 240 RGBA), 67 MiB for the 225 frames more; the two runs stay flat. 16 MiB
  // allows for ffmpeg's own buffers and allocator noise (measured: under 1 MiB).
  EXPECT_LT(many - few, 16 * 1024) << few << " KiB for 25 frames, " << many << " KiB for 250";
}

TEST(OutputFolders, AReadOnlyFolderSaysSo) {
  Tmpfs disk(1 << 20);
  NDR_MOUNT_OR_SKIP(disk);
  fs::create_directories(disk.dir() / "sub");
  ASSERT_TRUE(disk.make_read_only());
  const fs::path ro = disk.dir();
  const struct {
    std::string args;
    std::string error;
  } cases[] = {
      {render_args(ro / "new", ""),
       (ro / "new").string() + ": cannot create the output folder: Read-only file system"},
      {render_args(ro / "sub", ""),
       (ro / "sub").string() + ": the output folder is not writable: Read-only file system"},
      {render_args(ro / "sub" / "x.png", "--frame 0"),
       (ro / "sub" / "x.png").string() +
           ": the still's folder is not writable: Read-only file system"},
      {video_args(ro / "v.mp4"),
       (ro / "v.mp4").string() + ": the video's folder is not writable: Read-only file system"},
      {video_args(ro / "deeper" / "v.mp4"),
       (ro / "deeper" / "v.mp4").string() +
           ": cannot create the video's folder: Read-only file system"},
  };
  for (const auto& c : cases) {
    const CommandRun run = ndrender(c.args);
    EXPECT_EQ(run.exit_code, 3) << c.args;
    EXPECT_EQ(run.output, "ndrender: error: " + c.error + "\n");
  }
}

TEST(OutputFolders, NamesOfUpTo255BytesAreWritten) {
  const fs::path dir = output_faults_scratch("long_names");
  for (const std::size_t bytes : {243, 244, 250, 255}) {
    const fs::path still = dir / (std::string(bytes - 4, 's') + ".png");
    const CommandRun s = ndrender(render_args(still, "--frame 3"));
    EXPECT_EQ(s.exit_code, 0) << bytes << ": " << s.output;
    EXPECT_TRUE(frame_is_complete(still, {kWidth, kHeight})) << bytes;
  }
  if (find_ffmpeg()) {
    const fs::path video = dir / (std::string(251, 'v') + ".mp4");
    const CommandRun v = ndrender(video_args(video));
    EXPECT_EQ(v.exit_code, 0) << v.output;
    EXPECT_TRUE(fs::is_regular_file(video));
  }
  for (const std::string& name : names_in(dir)) EXPECT_NE(name[0], '.') << name;
}

TEST(OutputFolders, AFolderAtTheVideosNameIsRefusedBeforeAnyFrame) {
  if (!find_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = output_faults_scratch("video_is_a_folder");
  fs::create_directories(dir / "d.mp4");
  const CommandRun run =
      ndrender(video_args(dir / "d.mp4", "-o '" + (dir / "frames").string() + "'"));
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_EQ(run.output, "ndrender: error: " + (dir / "d.mp4").string() +
                            ": is a folder; expected a file name for the video\n");
  EXPECT_FALSE(fs::exists(dir / "frames")) << "frames were rendered first";
}

}  // namespace
}  // namespace ndr
