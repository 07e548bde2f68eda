// Benchmark of the guided tour's search (math/guided_search.h): tourr's search_geodesic by the
// holes index on 100 000 points in 10-D (four clusters at the corners of a square in a random
// plane, noise elsewhere), one core. Each iteration climbs from a random plane through up to five
// targets; the time per accepted target is reported and must be ≤ 1 s (the summary after the run
// prints it and exits 1 if not). A target costs a few tens of index evaluations, each one pass
// over the points (a 2 × 10 by 10 × N product in blocks and N exponentials).
//
//   bench_tour [Google Benchmark flags]
#include <benchmark/benchmark.h>
#include <ndrender/math/guided_search.h>

#include <Eigen/Dense>
#include <chrono>
#include <cstdio>

namespace {

Eigen::MatrixXd clustered_points(int n, int count) {
  ndr::PortableRandom random(2024);
  const Eigen::MatrixXd basis = ndr::random_frame(n, n, random);
  Eigen::MatrixXd local(n, count);
  for (int p = 0; p < count; ++p) {
    local(0, p) = (p % 2 ? 2.0 : -2.0) + 0.3 * random.normal();
    local(1, p) = ((p / 2) % 2 ? 2.0 : -2.0) + 0.3 * random.normal();
    for (int i = 2; i < n; ++i) local(i, p) = random.normal();
  }
  return basis * local;
}

double g_worst_per_target = 0;

void BM_GuidedSearchPerTarget(benchmark::State& state) {
  const ndr::ProjectionPursuit holes(ndr::PursuitIndex::kHoles,
                                     ndr::standardised(clustered_points(10, 100000)));
  std::uint64_t seed = 1;
  double targets = 0, seconds = 0;
  for (auto _ : state) {
    ndr::PortableRandom random(seed++);
    const Eigen::MatrixXd start = ndr::random_frame(10, 2, random);
    const auto t0 = std::chrono::steady_clock::now();
    const auto found = ndr::guided_targets(holes, start, 6, random);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    targets += static_cast<double>(found.size() > 1 ? found.size() - 1 : 1);
    benchmark::DoNotOptimize(found.back().index);
  }
  const double per_target = seconds / targets;
  g_worst_per_target = std::max(g_worst_per_target, per_target);
  state.counters["s_per_target"] = per_target;
}
BENCHMARK(BM_GuidedSearchPerTarget)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("guided search: %.3f s per target on 100 000 points in 10-D (target ≤ 1 s)\n",
              g_worst_per_target);
  return g_worst_per_target <= 1.0 ? 0 : 1;
}
