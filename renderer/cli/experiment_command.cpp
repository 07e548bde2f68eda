// `ndrender experiment gaussian --a A --b B --middle M [--pca K] [--step S] -o DIR`: the paper's
// experiment (§4.2, Fig. 3) on any data (experiment/gaussian_experiment.h). Writes
// DIR/distances.csv and DIR/distances.png and prints each method's minimum and its x.
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/core/atomic_file.h>
#include <ndrender/experiment/gaussian_experiment.h>
#include <ndrender/experiment/line_plot.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace ndr::cli {

namespace {

struct ExperimentGaussianOptions {
  std::string a, b, middle, out;
  int pca = 11;
  double step = 0.05;
};

void run_experiment_gaussian(const ExperimentGaussianOptions& o) {
  namespace fs = std::filesystem;
  GaussianExperimentOptions options;
  options.a = o.a;
  options.b = o.b;
  options.middle = o.middle;
  options.pca_components = o.pca;
  options.step = o.step;
  // The output folder first: a typo in -o should not cost a whole run.
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec || !fs::is_directory(o.out)) {
    throw OutputError(o.out, "cannot create the output folder" +
                                 (ec ? " (" + ec.message() + ")" : std::string()));
  }
  const GaussianExperimentResult result = run_gaussian_experiment(options);

  write_file_atomically(fs::path(o.out) / "distances.csv", result.csv());

  LinePlot plot;
  plot.title = "Bhattacharyya distance to the middle distribution (" +
               std::to_string(result.feature_dims) + "-D)";
  plot.x_label = "x   (0 = A, 1 = B)";
  plot.y_label = "Bhattacharyya distance";
  plot.x_markers = {0.5};
  for (size_t j = 0; j < result.methods.size(); ++j) {
    PlotSeries s;
    s.label = display_name(result.methods[j]);
    s.x = result.xs;
    for (size_t i = 0; i < result.xs.size(); ++i) s.y.push_back(result.distances(i, j));
    plot.series.push_back(std::move(s));
  }
  write_line_plot(fs::path(o.out) / "distances.png", plot);

  std::printf("samples: A %d, B %d, middle %d; dimension %d -> %d\n", result.samples_a,
              result.samples_b, result.samples_middle, result.input_dims, result.feature_dims);
  std::printf("%-18s %10s %22s\n", "method", "argmin x", "min distance");
  for (const MethodMinimum& m : result.minima()) {
    std::printf("%-18s %10.4g %22.17g\n", to_string(m.method).c_str(), m.x, m.distance);
  }
  std::printf("wrote %s and %s\n", shown((fs::path(o.out) / "distances.csv").string()).c_str(),
              shown((fs::path(o.out) / "distances.png").string()).c_str());
}

}  // namespace

void add_experiment_command(CLI::App& app, CommandResult& /*result*/) {
  CLI::App* experiment =
      app.add_subcommand("experiment", "Reproduce the paper's experiments on your data");
  experiment->require_subcommand(1);
  auto o = std::make_shared<ExperimentGaussianOptions>();
  CLI::App* cmd =
      experiment->add_subcommand("gaussian",
                                 "Bhattacharyya distance between Gaussians interpolated from A to "
                                 "B and the middle set M (paper §4.2)");
  cmd->add_option("--a", o->a,
                  "Set A (x = 0): a folder of greyscale images or a CSV file, one sample a line")
      ->required();
  cmd->add_option("--b", o->b, "Set B (x = 1), like A")->required();
  cmd->add_option("--middle", o->middle, "Set M, observed between A and B, like A")->required();
  add_integer_option(*cmd, "--pca", o->pca,
                     "PCA over the union to K dimensions (0 = keep the vectors)",
                     kNonNegativeIntegers);
  add_real_option(*cmd, "--step", o->step, "Step S of x from 0 to 1", {0.0, 1.0, true});
  cmd->add_option("-o,--output", o->out, "Output folder for distances.csv and distances.png")
      ->required();
  cmd->callback([o] { run_experiment_gaussian(*o); });
}

}  // namespace ndr::cli
