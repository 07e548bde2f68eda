// The Gaussian half of the Python module: math/gaussian_interpolation.h and math/bhattacharyya.h,
// called as `ndrender interp gaussian` and `ndrender bhattacharyya` call them.
#include "gaussian_bindings.h"

#include <ndrender/math/bhattacharyya.h>
#include <ndrender/math/gaussian_interpolation.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <vector>

#include "numpy_arrays.h"

namespace ndr::python {

namespace py = pybind11;

namespace {

// N_x for each sample: (mean, cov) for a scalar x, else arrays of shape S + (n,) and S + (n, n).
py::tuple gaussians_at(const GaussianInterpolation& interpolation, const py::object& x) {
  const double n_values = interpolation.dim();
  const Samples samples = samples_of(x, "x", n_values + n_values * n_values);
  if (samples.scalar) {
    const Gaussian g = interpolation.at(samples.values.front());
    return py::make_tuple(g.mean, g.cov);
  }
  const py::ssize_t n = interpolation.dim();
  std::vector<py::ssize_t> mean_shape = samples.shape;
  mean_shape.push_back(n);
  std::vector<py::ssize_t> cov_shape = mean_shape;
  cov_shape.push_back(n);
  py::array_t<double> means(mean_shape);
  py::array_t<double> covs(cov_shape);
  double* m = means.mutable_data();
  double* c = covs.mutable_data();
  for (double v : samples.values) {
    const Gaussian g = interpolation.at(v);
    m = std::copy(g.mean.data(), g.mean.data() + n, m);
    for (py::ssize_t i = 0; i < n; ++i) {
      for (py::ssize_t j = 0; j < n; ++j) *c++ = g.cov(i, j);
    }
  }
  return py::make_tuple(means, covs);
}

Gaussian gaussian_of(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov) {
  return {mean, cov};
}

const char* const kMethodsDoc =
    "method: \"paper\" (eqs. 16-19: axes along the SO(n) geodesic, axis lengths linear), "
    "\"linear\" (eq. 20), \"log-euclidean\", \"affine-invariant\", \"bures-wasserstein\" or "
    "\"paper-matched\" (the paper's method with the eigenvector assignment of its §5).";

}  // namespace

void bind_gaussians(py::module_& m) {
  py::class_<GaussianInterpolation>(
      m, "GaussianInterpolation",
      (std::string(R"(N_x between N0 = N(mean0, cov0) (x = 0) and N1 = N(mean1, cov1) (x = 1).

GaussianInterpolation(mean0, cov0, mean1, cov1, method="paper")
The mean moves linearly (eq. 16) in every method; they differ in the covariance. )") +
       kMethodsDoc +
       "\nRaises InputError unless both are valid Gaussians (covariance symmetric positive "
       "definite) of one dimension. Immutable: may be shared by threads.")
          .c_str())
      .def(py::init([](const Eigen::VectorXd& mean0, const Eigen::MatrixXd& cov0,
                       const Eigen::VectorXd& mean1, const Eigen::MatrixXd& cov1,
                       const std::string& method) {
             return GaussianInterpolation(gaussian_of(mean0, cov0), gaussian_of(mean1, cov1),
                                          parse_gaussian_method(method));
           }),
           py::arg("mean0"), py::arg("cov0"), py::arg("mean1"), py::arg("cov1"),
           py::arg("method") = "paper")
      .def("__call__", &gaussians_at, py::arg("x"),
           "(mean, cov) of N_x; x may be an array of shape S, giving shapes S + (n,) and "
           "S + (n, n). Raises InputError at an x where N_x is no Gaussian (extrapolation).")
      .def(
          "frame_at",
          [](const GaussianInterpolation& g, double x) {
            const GaussianFrame f = g.frame_at(x);
            return py::make_tuple(f.mean, f.axes, f.axis_lengths);
          },
          py::arg("x"),
          "(mean, axes, axis_lengths) of N_x's drawable frame: for the paper's methods E_x of "
          "eq. 18, with the axes in matched order.")
      .def_property_readonly("method",
                             [](const GaussianInterpolation& g) { return to_string(g.method()); })
      .def_property_readonly("dim", &GaussianInterpolation::dim);

  m.def(
      "interpolate_gaussian",
      [](const Eigen::VectorXd& mean0, const Eigen::MatrixXd& cov0, const Eigen::VectorXd& mean1,
         const Eigen::MatrixXd& cov1, const py::object& x, const std::string& method) {
        const GaussianInterpolation interpolation(
            gaussian_of(mean0, cov0), gaussian_of(mean1, cov1), parse_gaussian_method(method));
        return gaussians_at(interpolation, x);
      },
      py::arg("mean0"), py::arg("cov0"), py::arg("mean1"), py::arg("cov1"), py::arg("x"),
      py::arg("method") = "paper",
      (std::string("(mean, cov) of N_x, the Gaussian interpolated from N(mean0, cov0) at x = 0 "
                   "to N(mean1, cov1) at x = 1;\nx may be an array of shape S, giving shapes "
                   "S + (n,) and S + (n, n). The same numbers as\n`ndrender interp gaussian "
                   "--from G0.json --to G1.json --at x --method M`.\n") +
       kMethodsDoc)
          .c_str());

  m.def(
      "bhattacharyya",
      [](const Eigen::VectorXd& mean0, const Eigen::MatrixXd& cov0, const Eigen::VectorXd& mean1,
         const Eigen::MatrixXd& cov1) {
        return bhattacharyya_distance(gaussian_of(mean0, cov0), gaussian_of(mean1, cov1));
      },
      py::arg("mean0"), py::arg("cov0"), py::arg("mean1"), py::arg("cov1"),
      "The Bhattacharyya distance between N(mean0, cov0) and N(mean1, cov1) (method.md §5):\n"
      "D_B = ⅛ Δμᵀ Σ̄⁻¹ Δμ + ½ ln(det Σ̄ / √(det Σ0 det Σ1)), Σ̄ = (Σ0 + Σ1)/2.");

  m.def("gaussian_methods", &gaussian_method_names,
        "The names interpolate_gaussian's method takes.");
}

}  // namespace ndr::python
