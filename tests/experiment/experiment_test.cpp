// The stages of the Gaussian experiment: PCA, the Gaussian fit, the sweep and its CSV, the plot.
#include <gtest/gtest.h>
#include <ndrender/core/error.h>
#include <ndrender/experiment/gaussian_experiment.h>
#include <ndrender/experiment/gaussian_fit.h>
#include <ndrender/experiment/line_plot.h>
#include <ndrender/experiment/pca.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace ndr {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(NDRENDER_SOURCE_DIR) / "tests/experiment/data";

TEST(Pca, FindsTheDirectionsOfLargestVariance) {
  // Samples spread 10× more along (1, 1, 0)/√2 than along (0, 0, 1), and not at all along
  // (1, −1, 0)/√2.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd samples(200, 3);
  for (int i = 0; i < 200; ++i) {
    const double a = 10 * normal(rng), b = normal(rng);
    samples.row(i) << a / std::sqrt(2.0) + 5, a / std::sqrt(2.0) - 1, b + 2;
  }
  const Pca pca(samples, 2);
  // Exact directions: the data have no component along (1, −1, 0), so the subspace is exact up
  // to rounding; the order by variance is certain at a ratio of ~100.
  EXPECT_NEAR(std::abs(pca.components()(0, 0)), 1 / std::sqrt(2.0), 1e-2);
  EXPECT_NEAR(std::abs(pca.components()(2, 1)), 1.0, 1e-2);
  EXPECT_GT(pca.variances()(0), 50 * pca.variances()(1));
  const Eigen::MatrixXd p = pca.project(samples);
  EXPECT_NEAR(p.col(0).mean(), 0.0, 1e-12);
  // Projecting loses nothing here: |y − m|² = |p|² for every sample.
  const Eigen::MatrixXd centred = samples.rowwise() - pca.mean().transpose();
  EXPECT_NEAR((centred.rowwise().squaredNorm() - p.rowwise().squaredNorm()).cwiseAbs().maxCoeff(),
              0.0, 1e-9);
  EXPECT_THROW(Pca(samples, 4), InputError);
  EXPECT_THROW(Pca(samples.topRows(3), 3), InputError);  // 3 samples span only 2 dimensions
}

TEST(FitGaussian, IsTheUnbiasedSampleCovariance) {
  Eigen::MatrixXd s(3, 2);
  s << 1, 2,  //
      3, 2,   //
      5, 8;
  const Gaussian g = fit_gaussian(s, "set");
  EXPECT_EQ(g.mean, Eigen::Vector2d(3, 4));
  // Σ = Σ (yᵢ − μ)(yᵢ − μ)ᵀ / (N − 1): deviations (−2, −2), (0, −2), (2, 4).
  EXPECT_DOUBLE_EQ(g.cov(0, 0), 8.0 / 2);
  EXPECT_DOUBLE_EQ(g.cov(0, 1), 12.0 / 2);
  EXPECT_DOUBLE_EQ(g.cov(1, 1), 24.0 / 2);
}

TEST(FitGaussian, SingularCovarianceHasAClearMessage) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Random(3, 5);
  try {
    fit_gaussian(s, "set A (faces/a)");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "set A (faces/a): the sample covariance of 3 samples in 5 dimensions is singular; "
                 "3 samples span at "
                 "most 2 of the 5 dimensions: use --pca K with K < 3");
  }
  EXPECT_THROW(fit_gaussian(s.topRows(1), "one"), InputError);
}

TEST(GaussianExperiment, StepsCoverZeroToOne) {
  const std::vector<double> xs = experiment_xs(0.05);
  ASSERT_EQ(xs.size(), 21u);
  EXPECT_EQ(xs.front(), 0.0);
  EXPECT_EQ(xs.back(), 1.0);
  EXPECT_EQ(experiment_xs(0.3).back(), 0.8999999999999999);  // 3·0.3: no x beyond 1
  EXPECT_EQ(experiment_xs(1).size(), 2u);
  EXPECT_THROW(experiment_xs(0), InputError);
  EXPECT_THROW(experiment_xs(1.5), InputError);
}

TEST(GaussianExperiment, RunsOnTheCsvFixture) {
  GaussianExperimentOptions o;
  o.a = kData / "a.csv";
  o.b = kData / "b.csv";
  o.middle = kData / "middle.csv";
  o.pca_components = 5;
  o.step = 0.25;
  const GaussianExperimentResult r = run_gaussian_experiment(o);
  EXPECT_EQ(r.input_dims, 8);
  EXPECT_EQ(r.feature_dims, 5);
  EXPECT_EQ(r.samples_a, 40);
  ASSERT_EQ(r.distances.rows(), 5);
  ASSERT_EQ(r.distances.cols(), static_cast<Eigen::Index>(all_gaussian_methods().size()));
  // Every method starts at D(N_A, N_M) and ends at D(N_B, N_M) (x = 0 and 1 give the inputs).
  for (Eigen::Index j = 0; j < r.distances.cols(); ++j) {
    EXPECT_NEAR(r.distances(0, j), bhattacharyya_distance(r.a, r.middle), 1e-9);
    EXPECT_NEAR(r.distances(4, j), bhattacharyya_distance(r.b, r.middle), 1e-9);
  }
  const std::string csv = r.csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "x,paper,linear,log-euclidean,affine-invariant,bures-wasserstein,paper-matched");
  EXPECT_NE(csv.find("\n0.25,"), std::string::npos);
  const std::vector<MethodMinimum> minima = r.minima();
  ASSERT_EQ(minima.size(), r.methods.size());
  for (size_t j = 0; j < minima.size(); ++j)
    EXPECT_EQ(minima[j].distance, r.distances.col(j).minCoeff());
}

TEST(GaussianExperiment, RejectsInconsistentSets) {
  const fs::path dir = fs::temp_directory_path() / ("ndr_experiment_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "two.csv") << "1,2\n3,4\n5,7\n";
  GaussianExperimentOptions o;
  o.a = kData / "a.csv";
  o.b = dir / "two.csv";
  o.middle = kData / "middle.csv";
  try {
    run_gaussian_experiment(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two.csv: samples have 2 values but"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
  o.b = kData / "b.csv";
  o.pca_components = 0;
  o.step = 0.5;
  EXPECT_NO_THROW(run_gaussian_experiment(o));
  o.pca_components = 9;  // more components than the 8 dimensions
  EXPECT_THROW(run_gaussian_experiment(o), InputError);
}

TEST(LinePlot, NiceTicks) {
  const std::vector<double> unit = nice_ticks(0, 1, 10);
  ASSERT_EQ(unit.size(), 11u);
  for (size_t i = 0; i < unit.size(); ++i) EXPECT_DOUBLE_EQ(unit[i], i * 0.1);
  const std::vector<double> t = nice_ticks(0.13, 2.71, 6);
  EXPECT_LE(t.front(), 0.13);
  EXPECT_GE(t.back(), 2.71);
  EXPECT_NEAR(t[1] - t[0], 0.5, 1e-12);
}

LinePlot three_parabolas() {
  LinePlot plot;
  plot.title = "title";
  plot.x_label = "x";
  plot.y_label = "y";
  for (int k = 0; k < 3; ++k) {
    PlotSeries s;
    s.label = "series " + std::to_string(k);
    for (int i = 0; i <= 10; ++i) {
      s.x.push_back(i / 10.0);
      s.y.push_back((k + 1) * (i / 10.0 - 0.5) * (i / 10.0 - 0.5));
    }
    plot.series.push_back(s);
  }
  return plot;
}

// Whether the image I/O module (encode/image_io.h) is mapped into this process.
bool image_io_module_loaded() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (line.find("libndrender_imageio") != std::string::npos) return true;
  }
  return false;
}

// The plot draws every series in its own colour and the text in dark ink on white.
TEST(LinePlot, DrawsSeriesLegendAndText) {
  const LinePlot plot = three_parabolas();
  const FloatImage image = render_line_plot(plot);
  ASSERT_EQ(image.width, plot.width);
  ASSERT_EQ(image.height, plot.height);
  ASSERT_EQ(image.channels, 3);
  // Count pixels close to each series colour (within 0.05 per channel): lines, markers, legend.
  for (size_t k = 0; k < 3; ++k) {
    const auto c = plot_color(k);
    int hits = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
      const float* it = &image.pixels[i];
      if (std::abs(it[0] - c[0]) < 0.05 && std::abs(it[1] - c[1]) < 0.05 &&
          std::abs(it[2] - c[2]) < 0.05)
        ++hits;
    }
    EXPECT_GT(hits, 300) << "series " << k;
  }
  // Text and axes: dark pixels exist (the ink is 0.15 grey).
  int dark = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 3)
    dark += image.pixels[i] < 0.3 && image.pixels[i + 1] < 0.3 ? 1 : 0;
  EXPECT_GT(dark, 1000);
  const fs::path png =
      fs::temp_directory_path() / ("ndr_plot_" + std::to_string(::getpid()) + ".png");
  write_line_plot(png, plot);
  EXPECT_GT(fs::file_size(png), 1000u);
  fs::remove(png);
  EXPECT_THROW(write_line_plot("/nonexistent-folder/p.png", plot), OutputError);
}

// The plot is drawn and written by the project (cairo, encode/png_writer.h): the image I/O module
// is not loaded for it. ctest runs each TEST in a process of its own; run together, an earlier
// test may have loaded the module already.
TEST(LinePlot, NeedsNoImageIoModule) {
  if (image_io_module_loaded()) GTEST_SKIP() << "the image I/O module was loaded by another test";
  const fs::path png =
      fs::temp_directory_path() / ("ndr_plot_module_" + std::to_string(::getpid()) + ".png");
  write_line_plot(png, three_parabolas());
  fs::remove(png);
  EXPECT_FALSE(image_io_module_loaded());
}

}  // namespace
}  // namespace ndr
