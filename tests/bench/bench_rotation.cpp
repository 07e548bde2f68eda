// Benchmark of the rotation core: the one-time decomposition (the default symmetric-eigen path,
// and the real Schur reference path) and the per-frame power R^x of RotationPower, against, on the
// same matrices in the same run:
//   - one n×n GEMM (the floor for forming R^x),
//   - Eigen's RealSchur alone (the floor of the reference decomposition, and the baseline the
//     fast path is measured against: ≥ 5× faster at n = 256, ≥ 10× at n = 1024),
//   - Eigen's unsupported MatrixPower, MatrixPower<MatrixXd>(R)(x) (fresh, as a user calls it; and
//     cached, reusing one MatrixPower object, for reference),
//   - expm(x·L) with L = logm(R) computed once,
//   - and, up to n = 256, the default decomposition's worst case (an isoclinic rotation) against
//     RealSchur of the same matrix.
// After the runs a summary prints the ratios per n and checks the targets at n = 256 and
// n = 1024, and an accuracy table: at every n whose two decompositions ran, the default path
// against the RealSchur reference (max |Δ| of R^x, target 1e-10) and the orthogonality of R^x
// (max |RᵀR − I|, target 1e-12·n). This is where the n = 1024 agreement is checked; ctest's
// tests/math/rotation_decomposition_test.cpp stops at n = 256 to stay fast.
//
//   bench_rotation [--ndr_max_n=N] [Google Benchmark flags]
// --ndr_max_n (default 1024) drops the larger sizes: n = 1024 alone takes several minutes (its
// MatrixPower and RealSchur runs are one iteration each of 10-30 s).
#include <benchmark/benchmark.h>
#include <ndrender/math/eigen_decompositions.h>
#include <ndrender/math/rotation_power.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace {

const Eigen::MatrixXd& rotation_of_size(int n) {
  static std::map<int, Eigen::MatrixXd> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  std::mt19937_64 rng(12345u + static_cast<unsigned>(n));
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ();
  if (q.determinant() < 0) q.col(0) *= -1.0;
  return cache.emplace(n, std::move(q)).first->second;
}

// The worst case of the default path: an isoclinic rotation (every plane turned by the same
// angle, in a random basis), where S = cos θ·I and all n eigenvectors form one cluster, so the
// small real Schur form is n×n.
const Eigen::MatrixXd& isoclinic_rotation_of_size(int n) {
  static std::map<int, Eigen::MatrixXd> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const Eigen::MatrixXd& q = rotation_of_size(n);
  Eigen::MatrixXd block = Eigen::MatrixXd::Identity(n, n);
  const double c = std::cos(1.1), s = std::sin(1.1);
  for (int j = 0; j + 1 < n; j += 2) {
    block(j, j) = block(j + 1, j + 1) = c;
    block(j + 1, j) = s;
    block(j, j + 1) = -s;
  }
  return cache.emplace(n, q * block * q.transpose()).first->second;
}

void bm_isoclinic_decomposition(benchmark::State& state) {
  const Eigen::MatrixXd& r = isoclinic_rotation_of_size(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ndr::RotationPower p(r);
    benchmark::DoNotOptimize(p.angles().data());
  }
}

void bm_isoclinic_real_schur(benchmark::State& state) {
  const Eigen::MatrixXd& r = isoclinic_rotation_of_size(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Eigen::RealSchur<Eigen::MatrixXd> schur(r, /*computeU=*/true);
    benchmark::DoNotOptimize(schur.matrixT().data());
  }
}

// x changes every frame, as in an animation.
double frame_x(std::int64_t i) { return 0.3 + 1e-3 * static_cast<double>(i % 1000); }

void bm_decomposition(benchmark::State& state) {
  const Eigen::MatrixXd& r = rotation_of_size(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ndr::RotationPower p(r);
    benchmark::DoNotOptimize(p.angles().data());
  }
}

void bm_decomposition_schur(benchmark::State& state) {
  const Eigen::MatrixXd& r = rotation_of_size(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ndr::RotationPower p(r, {}, ndr::RotationDecomposition::kRealSchur);
    benchmark::DoNotOptimize(p.angles().data());
  }
}

void bm_real_schur(benchmark::State& state) {
  const Eigen::MatrixXd& r = rotation_of_size(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Eigen::RealSchur<Eigen::MatrixXd> schur(r, /*computeU=*/true);
    benchmark::DoNotOptimize(schur.matrixT().data());
  }
}

void bm_power(benchmark::State& state) {
  const Eigen::MatrixXd& r = rotation_of_size(static_cast<int>(state.range(0)));
  const ndr::RotationPower p(r);
  std::int64_t i = 0;
  for (auto _ : state) {
    Eigen::MatrixXd rx = p.power(frame_x(i++));
    benchmark::DoNotOptimize(rx.data());
  }
}

void bm_gemm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd& r = rotation_of_size(n);
  const Eigen::MatrixXd b = r.transpose();
  for (auto _ : state) {
    Eigen::MatrixXd c(n, n);
    c.noalias() = r * b;
    benchmark::DoNotOptimize(c.data());
  }
}

void bm_matrix_power_fresh(benchmark::State& state) {
  const Eigen::MatrixXd& r = rotation_of_size(static_cast<int>(state.range(0)));
  std::int64_t i = 0;
  for (auto _ : state) {
    Eigen::MatrixXd rx = Eigen::MatrixPower<Eigen::MatrixXd>(r)(frame_x(i++));
    benchmark::DoNotOptimize(rx.data());
  }
}

void bm_matrix_power_cached(benchmark::State& state) {
  const Eigen::MatrixXd& r = rotation_of_size(static_cast<int>(state.range(0)));
  Eigen::MatrixPower<Eigen::MatrixXd> mp(r);
  Eigen::MatrixXd warm = mp(0.5);  // the Schur form is computed on the first call
  benchmark::DoNotOptimize(warm.data());
  std::int64_t i = 0;
  for (auto _ : state) {
    Eigen::MatrixXd rx = mp(frame_x(i++));
    benchmark::DoNotOptimize(rx.data());
  }
}

void bm_expm_of_scaled_log(benchmark::State& state) {
  const Eigen::MatrixXd& r = rotation_of_size(static_cast<int>(state.range(0)));
  const Eigen::MatrixXd l = r.log();  // once, not timed
  std::int64_t i = 0;
  for (auto _ : state) {
    Eigen::MatrixXd rx = (frame_x(i++) * l).exp();
    benchmark::DoNotOptimize(rx.data());
  }
}

// Records every run's CPU time per "family/n" for the summary; with --benchmark_repetitions the
// fastest repetition counts (the least disturbed by other processes on a shared machine).
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      const std::string name = run.benchmark_name();
      const auto slash = name.find('/');
      if (slash == std::string::npos) continue;
      const int n = std::atoi(name.c_str() + slash + 1);
      const double seconds =
          run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      auto [it, inserted] = seconds_[name.substr(0, slash)].emplace(n, seconds);
      if (!inserted) it->second = std::min(it->second, seconds);
    }
    ConsoleReporter::ReportRuns(runs);
  }

  double get(const std::string& family, int n) const {
    auto f = seconds_.find(family);
    if (f == seconds_.end()) return 0;
    auto t = f->second.find(n);
    return t == f->second.end() ? 0 : t->second;
  }

  // The accuracy of the default path at every n whose two decompositions were timed (so that
  // --benchmark_filter also chooses which sizes are checked). Not timed: one more decomposition
  // by each path per n.
  void print_accuracy(const std::vector<int>& sizes) const {
    std::printf("\nAccuracy of the default decomposition (symmetric eigen) against RealSchur\n");
    std::printf("%6s %22s %14s %26s %14s\n", "n", "max|R^x fast - ref|", "<= 1e-10",
                "max|RxT Rx - I| / n", "<= 1e-12");
    for (int n : sizes) {
      if (get("decomposition", n) == 0 || get("decomposition_schur", n) == 0) continue;
      const Eigen::MatrixXd& r = rotation_of_size(n);
      const ndr::RotationPower fast(r);
      const ndr::RotationPower reference(r, {}, ndr::RotationDecomposition::kRealSchur);
      double agreement = 0, orthogonality = 0;
      for (double x : {-0.7, 0.3, 1.0, 1.9}) {
        const Eigen::MatrixXd a = fast.power(x);
        agreement = std::max(agreement, (a - reference.power(x)).cwiseAbs().maxCoeff());
        const Eigen::MatrixXd ata = a.transpose() * a - Eigen::MatrixXd::Identity(n, n);
        orthogonality = std::max(orthogonality, ata.cwiseAbs().maxCoeff() / n);
      }
      std::printf("%6d %22.3g %14s %26.3g %14s\n", n, agreement,
                  agreement <= 1e-10 ? "met" : "MISSED", orthogonality,
                  orthogonality <= 1e-12 ? "met" : "MISSED");
    }
  }

  void print_summary(const std::vector<int>& sizes) const {
    std::printf("\nRatios of CPU times (MP, MPcached, expm: > 1 means RotationPower is faster)\n");
    std::printf("%6s %12s %12s %12s %14s %14s %12s %12s %14s\n", "n", "power ms", "decomp ms",
                "MP/power", "MPcached/pow", "expm/power", "power/GEMM", "Schur/decomp",
                "decSchur/Schur");
    for (int n : sizes) {
      const double power = get("power", n), decomp = get("decomposition", n);
      if (power == 0 && decomp == 0) continue;  // filtered out
      auto ratio = [](double a, double b) { return (a > 0 && b > 0) ? a / b : 0.0; };
      std::printf("%6d %12.4f %12.4f %12.1f %14.1f %14.1f %12.2f %12.2f %14.2f\n", n, power * 1e3,
                  decomp * 1e3, ratio(get("matrix_power_fresh", n), power),
                  ratio(get("matrix_power_cached", n), power),
                  ratio(get("expm_of_scaled_log", n), power), ratio(power, get("gemm", n)),
                  ratio(get("real_schur", n), decomp),
                  ratio(get("decomposition_schur", n), get("real_schur", n)));
    }
    const int n = 256;
    const double power = get("power", n);
    if (power > 0 && get("matrix_power_fresh", n) > 0 && get("expm_of_scaled_log", n) > 0) {
      auto verdict = [](bool ok) { return ok ? "met" : "MISSED"; };
      const double mp = get("matrix_power_fresh", n) / power;
      const double ex = get("expm_of_scaled_log", n) / power;
      const double gm = power / get("gemm", n);
      std::printf("\nTargets of the per-frame power at n = 256:\n");
      std::printf("  power >= 50x faster than MatrixPower: %.1fx  %s\n", mp, verdict(mp >= 50));
      std::printf("  power >= 3x faster than expm(x*L):    %.1fx  %s\n", ex, verdict(ex >= 3));
      std::printf("  power <= 1.5x one GEMM:               %.2fx  %s\n", gm, verdict(gm <= 1.5));
    }
    for (int at : sizes) {
      const double iso = get("isoclinic_decomposition", at);
      const double iso_schur = get("isoclinic_real_schur", at);
      if (iso == 0 || iso_schur == 0) continue;
      std::printf(
          "Worst case, isoclinic n = %d (one cluster of n): default %.1f ms, RealSchur "
          "alone %.1f ms, RealSchur / default %.2fx\n",
          at, iso * 1e3, iso_schur * 1e3, iso_schur / iso);
    }
    // The decomposition's targets need only the three decomposition families, so that
    // --benchmark_filter='(decomposition|real_schur)' prints them.
    std::printf("\nTargets of the decomposition (CPU time of Eigen's RealSchur alone / ours):\n");
    for (const auto& [at, target] : {std::pair{256, 5.0}, std::pair{1024, 10.0}}) {
      const double schur = get("real_schur", at), decomp = get("decomposition", at);
      const double reference = get("decomposition_schur", at);
      if (schur == 0 || decomp == 0) continue;
      std::printf(
          "  n = %4d: default (symmetric eigen) >= %.0fx faster than RealSchur: %.2fx  %s\n", at,
          target, schur / decomp, schur / decomp >= target ? "met" : "MISSED");
      if (reference > 0) {
        std::printf("  n = %4d: reference path <= 2x RealSchur: %.2fx  %s\n", at, reference / schur,
                    reference / schur <= 2 ? "met" : "MISSED");
      }
    }
  }

 private:
  std::map<std::string, std::map<int, double>> seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  int max_n = 1024;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--ndr_max_n=", 12) == 0) {
      max_n = std::atoi(argv[i] + 12);
    } else {
      args.push_back(argv[i]);
    }
  }
  std::vector<int> sizes;
  for (int n : {4, 16, 64, 256, 1024}) {
    if (n <= max_n) sizes.push_back(n);
  }
  struct Family {
    const char* name;
    void (*fn)(benchmark::State&);
    double min_time;  // seconds; the slow baselines stop after one iteration at large n
  };
  const Family families[] = {{"decomposition", bm_decomposition, 0.2},
                             {"decomposition_schur", bm_decomposition_schur, 0.2},
                             {"real_schur", bm_real_schur, 0.2},
                             {"power", bm_power, 0.5},
                             {"gemm", bm_gemm, 0.5},
                             {"matrix_power_fresh", bm_matrix_power_fresh, 0.2},
                             {"matrix_power_cached", bm_matrix_power_cached, 0.2},
                             {"expm_of_scaled_log", bm_expm_of_scaled_log, 0.5},
                             {"isoclinic_decomposition", bm_isoclinic_decomposition, 0.2},
                             {"isoclinic_real_schur", bm_isoclinic_real_schur, 0.2}};
  for (int n : sizes) rotation_of_size(n);  // build the inputs before any timing
  // n-major order: the runs compared with each other at one n follow each other in time, so a
  // change in the load of a shared machine affects them alike.
  for (int n : sizes) {
    for (const Family& f : families) {
      // The isoclinic worst case stops at 256 (at 1024 each run is minutes).
      if (n > 256 && std::strncmp(f.name, "isoclinic", 9) == 0) continue;
      benchmark::RegisterBenchmark(f.name, f.fn)
          ->Arg(n)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(f.min_time);
    }
  }
  int new_argc = static_cast<int>(args.size());
  benchmark::Initialize(&new_argc, args.data());
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_summary(sizes);
  reporter.print_accuracy(sizes);
  benchmark::Shutdown();
  return 0;
}
