// Benchmark of the Python module's call overhead: RotationPower(R).power(x) at n = 16 called from
// Python (the ndrender module of renderer/python, imported into an embedded interpreter) against
// the same call in C++, in the same run. The target: < 20 µs of overhead a call.
//
//   cpp_power       ndr::RotationPower::power(x) in C++ (a 16×16 result, about 1 µs)
//   python_power    rp.power(x) in a Python loop (bytecode, the pybind11 dispatch, the float
//                   argument, the numpy array returned and freed): what a Python user pays
//   python_call     the same bound method called from C++ through pybind11 (no bytecode)
// The summary prints the overhead, python_power − cpp_power, per call.
//
// And numpy data into a scene, Scene.from_dict with arrays (no JSON text), against copying the
// same arrays once in numpy (the least any taking of the data costs), in the same run:
//   from_dict_points   1 000 000 points in 8-D with a class column (target ≤ 1 s)
//   from_dict_mesh     a mesh of 1 000 000 vertices in 3-D and 999 999 edges
//   copy_points, copy_mesh   X.copy() (and E.copy()) of the same arrays
// The memory bound (≤ 2× the arrays' bytes at the peak) needs a fresh process for ru_maxrss: it
// is tests/python/test_numpy_scene.py's.
//
//   bench_python [Google Benchmark flags]
// It needs the module built (build/python/ndrender) and Debian's python3 with numpy.
#include <benchmark/benchmark.h>
#include <ndrender/math/rotation_power.h>
#include <pybind11/eigen.h>
#include <pybind11/embed.h>

#include <Eigen/Dense>
#include <cstdio>
#include <map>
#include <random>
#include <string>

namespace py = pybind11;

namespace {

constexpr int kN = 16;
constexpr int kCallsPerIteration = 1000;  // Python loop length per benchmark iteration

Eigen::MatrixXd rotation16() {
  std::mt19937_64 rng(12345u + kN);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(kN, kN, [&] { return normal(rng); });
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ();
  if (q.determinant() < 0) q.col(0) *= -1.0;
  return q;
}

// The time of one call (the CPU time divided by the calls), shown as "per_call".
void set_per_call(benchmark::State& state) {
  state.counters["per_call"] =
      benchmark::Counter(kCallsPerIteration, benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
}

void bm_cpp_power(benchmark::State& state) {
  const ndr::RotationPower p(rotation16());
  double x = 0.3;
  for (auto _ : state) {
    for (int i = 0; i < kCallsPerIteration; ++i) {
      Eigen::MatrixXd r = p.power(x);
      benchmark::DoNotOptimize(r.data());
      benchmark::ClobberMemory();
    }
  }
  set_per_call(state);
}

void bm_python_power(benchmark::State& state) {
  py::dict scope;
  scope["ndrender"] = py::module_::import("ndrender");
  scope["R"] = rotation16();
  py::exec(R"(
rp = ndrender.RotationPower(R)
def loop(calls, x=0.3):
    for _ in range(calls):
        rp.power(x)
)",
           scope);
  const py::object loop = scope["loop"];
  for (auto _ : state) loop(kCallsPerIteration);
  set_per_call(state);
}

void bm_python_call(benchmark::State& state) {
  const py::object rp = py::module_::import("ndrender").attr("RotationPower")(rotation16());
  const py::object power = rp.attr("power");
  const py::float_ x(0.3);
  for (auto _ : state) {
    for (int i = 0; i < kCallsPerIteration; ++i) {
      py::object r = power(x);
      benchmark::DoNotOptimize(r.ptr());
    }
  }
  set_per_call(state);
}

// The arrays and dicts of the from_dict benchmarks, made once.
py::dict numpy_scenes() {
  py::dict scope;
  scope["ndrender"] = py::module_::import("ndrender");
  py::exec(R"(
import numpy as np
rng = np.random.default_rng(7)
X = rng.standard_normal((1_000_000, 8))
cls = np.arange(1_000_000) % 5
points = {"dim": 8, "image": {"width": 64, "height": 64},
          "objects": [{"shape": {"type": "points", "points": X, "data": {"cls": cls},
                                 "color_by": "cls", "color_map": "okabe-ito"}}]}
V = rng.standard_normal((1_000_000, 3))
E = np.stack([np.arange(999_999), np.arange(1, 1_000_000)], 1)
mesh = {"dim": 3, "image": {"width": 64, "height": 64},
        "objects": [{"shape": {"type": "mesh", "vertices": V, "edges": E}}]}
)",
           scope);
  return scope;
}

void bm_python_code(benchmark::State& state, const char* code) {
  const py::dict scope = numpy_scenes();  // made before the timing, for each benchmark
  for (auto _ : state) py::exec(code, scope);
}

// The fastest repetition of each benchmark's CPU time per call, for the summary.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      const double seconds = run.GetAdjustedCPUTime() /
                             benchmark::GetTimeUnitMultiplier(run.time_unit) / kCallsPerIteration;
      auto [it, inserted] = seconds_.emplace(run.run_name.function_name, seconds);
      if (!inserted) it->second = std::min(it->second, seconds);
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void print_summary() const {
    const double cpp = get("cpp_power"), python = get("python_power"), call = get("python_call");
    print_numpy_summary();
    if (cpp <= 0 || python <= 0) return;
    const double overhead = python - cpp;
    std::printf("\nRotationPower(R).power(x), n = %d, CPU time per call:\n", kN);
    std::printf("  C++ %.2f us, Python %.2f us (from C++ through pybind11: %.2f us)\n", cpp * 1e6,
                python * 1e6, call * 1e6);
    std::printf("  Python overhead %.2f us per call (%.1fx the C++ call); target < 20 us: %s\n",
                overhead * 1e6, python / cpp, overhead < 20e-6 ? "met" : "MISSED");
  }

  void print_numpy_summary() const {
    const double points = get("from_dict_points") * kCallsPerIteration;
    const double mesh = get("from_dict_mesh") * kCallsPerIteration;
    const double copy_points = get("copy_points") * kCallsPerIteration;
    const double copy_mesh = get("copy_mesh") * kCallsPerIteration;
    if (points > 0 && copy_points > 0) {
      std::printf(
          "\nScene.from_dict, 1e6 points in 8-D: %.3f s (%.1fx a numpy copy of them); "
          "target <= 1 s: %s\n",
          points, points / copy_points, points <= 1.0 ? "met" : "MISSED");
    }
    if (mesh > 0 && copy_mesh > 0) {
      std::printf("Scene.from_dict, a mesh of 1e6 vertices and edges: %.3f s (%.1fx a copy)\n",
                  mesh, mesh / copy_mesh);
    }
  }

 private:
  double get(const std::string& name) const {
    const auto it = seconds_.find(name);
    return it == seconds_.end() ? 0 : it->second;
  }
  std::map<std::string, double> seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  const py::scoped_interpreter interpreter;
  py::module_::import("sys").attr("path").attr("insert")(0, NDRENDER_PYTHON_DIR);
  py::module_::import("ndrender");  // fail here, before timing, if the module is missing
  benchmark::RegisterBenchmark("cpp_power", bm_cpp_power)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("python_power", bm_python_power)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("python_call", bm_python_call)->Unit(benchmark::kMillisecond);
  const auto code = [](const char* name, const char* text) {
    benchmark::RegisterBenchmark(name, bm_python_code, text)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  };
  code("from_dict_points", "s = ndrender.Scene.from_dict(points); del s");
  code("copy_points", "c = X.copy(); del c");
  code("from_dict_mesh", "s = ndrender.Scene.from_dict(mesh); del s");
  code("copy_mesh", "c = (V.copy(), E.copy()); del c");
  benchmark::Initialize(&argc, argv);
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_summary();
  benchmark::Shutdown();
  return 0;
}
