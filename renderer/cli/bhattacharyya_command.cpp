// `ndrender bhattacharyya G0.json G1.json`: prints the Bhattacharyya distance between two Gaussian
// JSON files (method.md §5; math/bhattacharyya.h) with 17 significant digits.
#include <ndrender/cli/commands.h>
#include <ndrender/math/bhattacharyya.h>
#include <ndrender/math/gaussian_io.h>

#include <cstdio>
#include <memory>
#include <string>

namespace ndr::cli {

namespace {

struct BhattacharyyaOptions {
  std::string first;
  std::string second;
};

void run_bhattacharyya(const BhattacharyyaOptions& options) {
  const Gaussian g0 = read_gaussian_file(options.first);
  const Gaussian g1 = read_gaussian_file(options.second);
  if (g0.mean.size() != g1.mean.size()) {
    throw InputError(SourceLocation{options.second, 0, 0, {}},
                     "is a " + std::to_string(g1.mean.size()) + "-D Gaussian but " + options.first +
                         " is " + std::to_string(g0.mean.size()) +
                         "-D; expected the same dimension");
  }
  std::printf("%.17g\n", bhattacharyya_distance(g0, g1));
}

}  // namespace

void add_bhattacharyya_command(CLI::App& app, CommandResult& /*result*/) {
  auto options = std::make_shared<BhattacharyyaOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bhattacharyya", "Print the Bhattacharyya distance between two Gaussian JSON files");
  cmd->add_option("G0", options->first, "First Gaussian: {\"mean\": [...], \"cov\": [[...], ...]}")
      ->required();
  cmd->add_option("G1", options->second, "Second Gaussian")->required();
  cmd->callback([options] { run_bhattacharyya(*options); });
}

}  // namespace ndr::cli
