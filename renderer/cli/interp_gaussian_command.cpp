// `ndrender interp gaussian --from G0.json --to G1.json --at X [--method NAME]`: prints N_X, the
// Gaussian interpolated from G0 (X = 0) to G1 (X = 1), as Gaussian JSON with 17 significant
// digits (math/gaussian_io.h). NAME is one of math/gaussian_interpolation.h's methods, default
// "paper" (eqs. 16-19).
#include <ndrender/cli/commands.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/math/gaussian_interpolation.h>
#include <ndrender/math/gaussian_io.h>

#include <cstdio>
#include <memory>
#include <string>

namespace ndr::cli {

namespace {

struct InterpGaussianOptions {
  std::string from;
  std::string to;
  double at = 0;
  std::string method = "paper";
};

void run_interp_gaussian(const InterpGaussianOptions& options) {
  const GaussianMethod method = parse_gaussian_method(options.method);
  const Gaussian g0 = read_gaussian_file(options.from);
  const Gaussian g1 = read_gaussian_file(options.to);
  if (g0.mean.size() != g1.mean.size()) {
    throw InputError(SourceLocation{options.to, 0, 0, {}},
                     "is a " + std::to_string(g1.mean.size()) + "-D Gaussian but " +
                         printable(options.from) + " is " + std::to_string(g0.mean.size()) +
                         "-D; expected the same dimension");
  }
  const GaussianInterpolation interpolation(g0, g1, method);
  const Gaussian g = interpolation.at(options.at);  // refuses an x where N_x is no Gaussian
  const std::string json = gaussian_to_json(g);
  std::fwrite(json.data(), 1, json.size(), stdout);
}

}  // namespace

void add_interp_gaussian_command(CLI::App& interp, CommandResult& /*result*/) {
  auto options = std::make_shared<InterpGaussianOptions>();
  CLI::App* cmd = interp.add_subcommand("gaussian",
                                        "Print the Gaussian interpolated between two Gaussian JSON "
                                        "files at X (0 = --from, 1 = --to)");
  cmd->add_option("--from", options->from,
                  "Gaussian at X = 0: {\"mean\": [...], \"cov\": [[...], ...]}")
      ->required();
  cmd->add_option("--to", options->to, "Gaussian at X = 1")->required();
  add_real_option(*cmd, "--at", options->at, "X, any real number (outside [0, 1] extrapolates)", {})
      ->default_str("")
      ->required();
  std::string names;
  for (const std::string& n : gaussian_method_names()) names += (names.empty() ? "" : "|") + n;
  cmd->add_option("--method", options->method, "Interpolation method: " + names)
      ->capture_default_str();
  cmd->callback([options] { run_interp_gaussian(*options); });
}

}  // namespace ndr::cli
