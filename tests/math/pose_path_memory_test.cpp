// The memory model of PosePath (pose_path.h, pose_path_bytes): the peak resident memory of
// building a path, measured in a child process, is within 1.5× of the model, for the geodesic
// through many keys and for the splines through a turn cut into many steps.
#include <gtest/gtest.h>
#include <ndrender/math/haar_rotation.h>
#include <ndrender/math/pose_path.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

namespace ndr {
namespace {

// The kB of a line of /proc/self/status ("VmHWM:", "VmRSS:").
double status_kb(const std::string& field) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind(field, 0) == 0) return std::stod(line.substr(field.size()));
  return 0;
}

// The peak resident bytes that f() adds, measured in a forked child (so the parent's heap is
// not reused): the high-water mark is reset first (clear_refs 5), then read after f().
double peak_bytes_of(const std::function<void()>& f) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return -1;
  const pid_t child = fork();
  if (child == 0) {
    std::ofstream("/proc/self/clear_refs") << "5";
    const double before = status_kb("VmRSS:");
    f();
    const double added = (status_kb("VmHWM:") - before) * 1024;
    (void)!write(pipe_fd[1], &added, sizeof added);
    _exit(0);
  }
  double added = -1;
  (void)!read(pipe_fd[0], &added, sizeof added);
  close(pipe_fd[0]);
  close(pipe_fd[1]);
  waitpid(child, nullptr, 0);
  return added;
}

PoseKey absolute(double t, const Eigen::MatrixXd& r) {
  return {t, Pose{r, Eigen::VectorXd::Zero(r.rows())}};
}

constexpr RotationInterpolation kGeodesic = RotationInterpolation::kGeodesic;

void expect_within_model(double measured, double model, const std::string& what) {
  std::printf("%s: measured %.1f MiB, model %.1f MiB\n", what.c_str(), measured / (1 << 20),
              model / (1 << 20));
  // 1.5×: the bound for every cost the check reports.
  EXPECT_LE(measured, 1.5 * model) << what;
  EXPECT_GE(measured, model / 1.5) << what;
}

// Under AddressSanitizer every allocation carries redzones and freed memory waits in quarantine,
// so the resident peak is ASan's, not the model's: these tests measure the release build only.
#if defined(__SANITIZE_ADDRESS__)
#define NDR_SKIP_UNDER_ASAN() GTEST_SKIP() << "AddressSanitizer's own memory is not the model's"
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NDR_SKIP_UNDER_ASAN() GTEST_SKIP() << "AddressSanitizer's own memory is not the model's"
#endif
#endif
#ifndef NDR_SKIP_UNDER_ASAN
#define NDR_SKIP_UNDER_ASAN() (void)0
#endif

TEST(PosePathMemory, TheGeodesicThroughManyKeysIsWithinTheModel) {
  NDR_SKIP_UNDER_ASAN();
  for (const int n : {4, 16, 48}) {
    const int keys = static_cast<int>(64e6 / pose_path_bytes(n, 1, kGeodesic));  // about 64 MB
    const double measured = peak_bytes_of([&] {
      PortableRandom random(7);
      std::vector<PoseKey> k;
      for (int i = 0; i < keys; ++i) k.push_back(absolute(i, haar_rotation(n, random)));
      const PosePath path(std::move(k));
      EXPECT_EQ(path.memory_bytes(), pose_path_bytes(n, keys, kGeodesic));
    });
    expect_within_model(measured, pose_path_bytes(n, keys, kGeodesic),
                        std::to_string(keys) + " geodesic keys in " + std::to_string(n) + "-D");
  }
}

TEST(PosePathMemory, ASplineThroughABigTurnIsWithinTheModel) {
  NDR_SKIP_UNDER_ASAN();
  for (const auto method : {RotationInterpolation::kCatmullRom, RotationInterpolation::kBSpline}) {
    for (const int n : {4, 12}) {
      // A turn cut into steps of 90°: about 64 MB of spline keys.
      const double steps = std::floor(64e6 / pose_path_bytes(n, 1, method));
      const double angle = steps * 0.5 * std::numbers::pi - 1e-3;
      std::vector<PoseKey> keys{absolute(0, Eigen::MatrixXd::Identity(n, n))};
      keys.push_back({100, Pose{Eigen::MatrixXd(), Eigen::VectorXd::Zero(n)},
                      RelativeTurn(n, {{0, 1, angle}})});
      const double model = pose_path_bytes(n, spline_key_count({0.0, angle}), method);
      const double measured = peak_bytes_of([&] {
        const PosePath path(keys, method);
        EXPECT_EQ(path.memory_bytes(), model);
      });
      expect_within_model(measured, model,
                          to_string(method) + " through a turn of " + std::to_string(angle) +
                              " rad in " + std::to_string(n) + "-D");
    }
  }
}

}  // namespace
}  // namespace ndr
