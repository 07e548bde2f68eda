// Outputs under hostile conditions, through the ndrender executable as a user runs it:
//  - a full disk (a small tmpfs): a failed write is exit 3 naming the file, no final-named file is
//    ever broken, and `--resume` with space available finishes the animation byte for byte as a
//    clean render (PNG 8 and 16 bit, EXR); the GIF preview, glTF and POV exports fail the same way;
//  - symlinks planted in a shared output folder, at the temporary names older versions used
//    (".frame_NNNN.<pid>.<counter>.tmp.png") and at the final names: nothing is written through
//    them.
// The tmpfs tests mount one (the test command runs as root) and skip with a message where mount
// is not allowed.
#include "output/output_faults.h"

#include <gtest/gtest.h>
#include <ndrender/output/frame_files.h>
#include <ndrender/output/render_manifest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ndr {
namespace {

namespace fs = std::filesystem;
using namespace ndr::test;

struct FrameFormat {
  std::string name;  // for messages
  std::string args;
  std::string extension;
};

class FullDisk : public testing::TestWithParam<FrameFormat> {};

TEST_P(FullDisk, FailsWithExit3LeavesNoBrokenFrameAndResumeFinishesExactly) {
  const FrameFormat& format = GetParam();
  // A clean render: the reference bytes, and how much room the frames need.
  const fs::path clean = output_faults_scratch("clean_" + format.name);
  ASSERT_EQ(ndrender(render_args(clean, format.args)).exit_code, 0);
  std::size_t total = 0;
  for (int f = 0; f < kFrames; ++f) {
    total += fs::file_size(frame_path(clean, f, kFrames, format.extension));
  }

  // Room for about half of the frames.
  Tmpfs disk(total / 2);
  NDR_MOUNT_OR_SKIP(disk);
  const fs::path out = disk.dir() / "f";
  const CommandRun full = ndrender(render_args(out, format.args + " --threads 2"));
  EXPECT_EQ(full.exit_code, 3) << full.output;
  EXPECT_EQ(full.output.rfind("ndrender: error: " + out.string() + "/frame_", 0), 0u)
      << full.output;
  EXPECT_NE(full.output.find("No space left on device"), std::string::npos) << full.output;
  EXPECT_EQ(std::count(full.output.begin(), full.output.end(), '\n'), 1) << full.output;

  // What is there under a final name is complete; nothing else is there.
  int complete = 0;
  for (const std::string& name : names_in(out)) {
    EXPECT_NE(name[0], '.') << "temporary left behind: " << name;
    if (name == kManifestName) continue;  // the folder's manifest (render_manifest.h), not a frame
    const FrameReport report = check_frame(out / name, {kWidth, kHeight});
    EXPECT_TRUE(report.complete()) << name << " " << report.describe();
    EXPECT_EQ(bytes_of(out / name), bytes_of(clean / name)) << name;
    ++complete;
  }
  EXPECT_LT(complete, kFrames) << "the disk never filled: the test shows nothing";

  // With room again, --resume redoes exactly the missing frames, byte for byte.
  ASSERT_TRUE(disk.resize(64 << 20));
  const CommandRun resumed = ndrender(render_args(out, format.args + " --resume"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(names_in(out), names_in(clean));
  for (int f = 0; f < kFrames; ++f) {
    const fs::path name = frame_path("", f, kFrames, format.extension);
    EXPECT_EQ(bytes_of(out / name), bytes_of(clean / name)) << name;
  }
  const CommandRun check = ndrender("frames '" + kScene + "' -o '" + out.string() +
                                    "' --check --width " + std::to_string(kWidth) + " --height " +
                                    std::to_string(kHeight) + " --format " + format.extension);
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

INSTANTIATE_TEST_SUITE_P(Formats, FullDisk,
                         testing::Values(FrameFormat{"png8", "", "png"},
                                         FrameFormat{"png16", "--bits 16", "png"},
                                         FrameFormat{"exr", "--format exr", "exr"}),
                         [](const auto& test) { return test.param.name; });

// SVG and PDF frames (cairo writes through AtomicFile's stream): the same rule.
class FullDiskVector : public testing::TestWithParam<std::string> {};

TEST_P(FullDiskVector, FailsWithExit3LeavesNoBrokenFrameAndResumeFinishesExactly) {
  const std::string& extension = GetParam();
  const fs::path clean = output_faults_scratch("clean_" + extension);
  ASSERT_EQ(ndrender(render_args(clean, "--format " + extension)).exit_code, 0);
  std::size_t total = 0;
  for (int f = 0; f < kFrames; ++f)
    total += fs::file_size(frame_path(clean, f, kFrames, extension));

  Tmpfs disk(total / 2);
  NDR_MOUNT_OR_SKIP(disk);
  const fs::path out = disk.dir() / "f";
  const CommandRun full = ndrender(render_args(out, "--format " + extension + " --threads 2"));
  EXPECT_EQ(full.exit_code, 3) << full.output;
  EXPECT_EQ(full.output.rfind("ndrender: error: " + out.string() + "/frame_", 0), 0u)
      << full.output;
  EXPECT_NE(full.output.find("No space left on device"), std::string::npos) << full.output;
  EXPECT_EQ(std::count(full.output.begin(), full.output.end(), '\n'), 1) << full.output;
  int complete = 0;
  for (const std::string& name : names_in(out)) {
    EXPECT_NE(name[0], '.') << "temporary left behind: " << name;
    EXPECT_EQ(bytes_of(out / name), bytes_of(clean / name)) << name;
    ++complete;
  }
  EXPECT_LT(complete, kFrames) << "the disk never filled: the test shows nothing";

  ASSERT_TRUE(disk.resize(64 << 20));
  const CommandRun resumed = ndrender(render_args(out, "--format " + extension + " --resume"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(names_in(out), names_in(clean));
  for (int f = 0; f < kFrames; ++f) {
    const fs::path name = frame_path("", f, kFrames, extension);
    EXPECT_EQ(bytes_of(out / name), bytes_of(clean / name)) << name;
  }
  const CommandRun check = ndrender("frames '" + kScene + "' -o '" + out.string() +
                                    "' --check --width " + std::to_string(kWidth) + " --height " +
                                    std::to_string(kHeight) + " --format " + extension);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  // A frame cut short is found.
  const fs::path first = out / frame_path("", 0, kFrames, extension);
  const std::string bytes = bytes_of(first);
  std::ofstream(first, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  const CommandRun cut = ndrender("frames '" + kScene + "' -o '" + out.string() +
                                  "' --check --width " + std::to_string(kWidth) + " --height " +
                                  std::to_string(kHeight) + " --format " + extension);
  EXPECT_EQ(cut.exit_code, 1) << cut.output;
}

INSTANTIATE_TEST_SUITE_P(Formats, FullDiskVector, testing::Values("svg", "pdf"));

TEST(FullDiskOtherWriters, GifPreviewFailsWithExit3AndLeavesNoPreview) {
  Tmpfs disk(8 << 20);
  NDR_MOUNT_OR_SKIP(disk);
  const fs::path out = disk.dir() / "f";
  ASSERT_EQ(ndrender(render_args(out, "")).exit_code, 0);
  disk.fill();
  const CommandRun run = ndrender(render_args(out, "--resume --gif"));
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_EQ(run.output.rfind("ndrender: error: " + (out / "preview.gif").string() + ": ", 0), 0u)
      << run.output;
  EXPECT_FALSE(fs::exists(out / "preview.gif"));
  for (const std::string& name : names_in(out)) EXPECT_NE(name[0], '.') << name;
}

TEST(FullDiskOtherWriters, GltfExportFailsWithExit3AndLeavesNoFile) {
  Tmpfs disk(1 << 20);
  NDR_MOUNT_OR_SKIP(disk);
  disk.fill();
  for (const std::string name : {"a.glb", "a.gltf"}) {
    const fs::path target = disk.dir() / name;
    const CommandRun run = ndrender("export gltf '" + kScene + "' -o '" + target.string() + "'");
    EXPECT_EQ(run.exit_code, 3) << run.output;
    EXPECT_EQ(run.output.rfind("ndrender: error: " + target.string() + ": ", 0), 0u) << run.output;
    EXPECT_EQ(names_in(disk.dir()), std::vector<std::string>{"filler"});
  }
}

TEST(FullDiskOtherWriters, PovExportFailsWithExit3AndLeavesNoFile) {
  Tmpfs disk(1 << 20);
  NDR_MOUNT_OR_SKIP(disk);
  const fs::path out = disk.dir() / "pov";
  fs::create_directories(out);
  disk.fill();
  const CommandRun run = ndrender("export pov '" + kScene + "' -o '" + out.string() + "'");
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_EQ(run.output.rfind("ndrender: error: " + (out / "frame_0000.pov").string() + ": ", 0), 0u)
      << run.output;
  EXPECT_TRUE(names_in(out).empty());
}

// The victim: a file outside the output folder that a planted symlink points at.
struct Victim {
  fs::path path;
  std::string bytes = "DATA\n";
  explicit Victim(const fs::path& dir) : path(dir / "victim") {
    std::ofstream(path, std::ios::binary) << bytes;
  }
  void expect_untouched() const {
    EXPECT_EQ(bytes_of(path), bytes) << "written through a planted symlink";
    struct stat st {};
    ASSERT_EQ(::lstat(path.c_str(), &st), 0);
    EXPECT_TRUE(S_ISREG(st.st_mode));
  }
};

// Symlinks to the victim at every temporary name the old scheme would have given the next
// `pids` processes: ".<stem>.<pid>.<counter>.tmp<ext>", for each stem and counter.
void plant_old_temporary_names(const fs::path& dir, const Victim& victim,
                               const std::vector<std::string>& stems_and_extensions, int pids,
                               int counters) {
  int next = 0;
  std::ifstream("/proc/sys/kernel/ns_last_pid") >> next;
  for (int pid = next; pid < next + pids; ++pid) {
    for (const std::string& stem_ext : stems_and_extensions) {
      const std::size_t dot = stem_ext.rfind('.');
      for (int n = 0; n < counters; ++n) {
        // Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string.
        std::string name(".");
        name.append(stem_ext, 0, dot).append(".").append(std::to_string(pid)).append(".");
        name.append(std::to_string(n)).append(".tmp").append(stem_ext, dot);
        fs::create_symlink(victim.path, dir / name);
      }
    }
  }
}

TEST(PlantedSymlinks, RenderWritesThroughNone) {
  const fs::path root = output_faults_scratch("symlinks_render");
  const Victim victim(root);
  const fs::path shared = root / "shared";
  fs::create_directories(shared);
  fs::permissions(shared, fs::perms::all);  // mkdir -m 777, as in a shared scratch folder
  plant_old_temporary_names(shared, victim, {"frame_0000.png", "frame_0001.png", "preview.gif"},
                            1000, 4);
  // And at final names: rename replaces a link, it never writes through it.
  fs::create_symlink(victim.path, shared / "frame_0001.png");
  fs::create_symlink(victim.path, shared / "preview.gif");
  const CommandRun run = ndrender("render '" + kScene + "' -o '" + shared.string() +
                                  "' --frames 0-1 --threads 1 -q --gif");
  // --gif needs every frame of the range: 0-1 are all there is.
  ASSERT_EQ(run.exit_code, 0) << run.output;
  victim.expect_untouched();
  EXPECT_TRUE(frame_is_complete(shared / "frame_0001.png", {96, 72}));
  EXPECT_FALSE(fs::is_symlink(shared / "frame_0001.png"));
  EXPECT_FALSE(fs::is_symlink(shared / "preview.gif"));
}

TEST(PlantedSymlinks, ExportsWriteThroughNone) {
  const fs::path root = output_faults_scratch("symlinks_export");
  const Victim victim(root);
  const fs::path shared = root / "shared";
  fs::create_directories(shared);
  fs::permissions(shared, fs::perms::all);
  plant_old_temporary_names(shared, victim, {"out.glb", "frame_0000.pov", "frame_0001.pov"}, 1000,
                            4);
  fs::create_symlink(victim.path, shared / "out.glb");
  fs::create_symlink(victim.path, shared / "frame_0000.pov");
  const CommandRun gltf =
      ndrender("export gltf '" + kScene + "' -o '" + (shared / "out.glb").string() + "'");
  EXPECT_EQ(gltf.exit_code, 0) << gltf.output;
  const CommandRun pov =
      ndrender("export pov '" + kScene + "' -o '" + shared.string() + "' --frames 0-1");
  EXPECT_EQ(pov.exit_code, 0) << pov.output;
  victim.expect_untouched();
  EXPECT_FALSE(fs::is_symlink(shared / "out.glb"));
  EXPECT_FALSE(fs::is_symlink(shared / "frame_0000.pov"));
}

}  // namespace
}  // namespace ndr
