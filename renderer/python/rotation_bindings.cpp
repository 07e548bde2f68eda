// The rotation half of the Python module. Every function is the library's (math/rotation_power.h,
// math/pose_path.h, math/rotation_check.h) called as the CLI's `ndrender interp rotation` calls
// it, so that the numbers are the same to the last bit.
#include "rotation_bindings.h"

#include <ndrender/core/error.h>
#include <ndrender/math/gaussian.h>
#include <ndrender/math/pose_path.h>
#include <ndrender/math/rotation_check.h>
#include <ndrender/math/rotation_power.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "numpy_arrays.h"

namespace ndr::python {

namespace py = pybind11;

namespace {

RotationDecomposition decomposition_named(const std::string& name) {
  if (name == "symmetric-eigen") return RotationDecomposition::kSymmetricEigen;
  if (name == "real-schur") return RotationDecomposition::kRealSchur;
  throw InputError("method: '" + printable(name) +
                   "' is not a decomposition; expected symmetric-eigen or real-schur");
}

RotationTolerance tolerance_of(double orthogonality) {
  if (!(orthogonality > 0)) {
    throw InputError(
        "tolerance: " + std::to_string(orthogonality) +
        " is not positive; expected the allowed max|RᵀR − I| per dimension, e.g. 1e-9");
  }
  return RotationTolerance{orthogonality};
}

// R_x = (R₁R₀ᵀ)^x · R₀ (eq. 13), exactly as `ndrender interp rotation --from --to --at` computes
// it (cli/interp_rotation_command.cpp).
class PoseInterpolation {
 public:
  PoseInterpolation(const Eigen::MatrixXd& r0, const Eigen::MatrixXd& r1, double orthogonality)
      : r0_(r0), relative_(relative_rotation(r0, r1, orthogonality)) {}

  Eigen::MatrixXd at(double x) const { return relative_.apply_power(x, r0_); }
  Eigen::Index dim() const { return r0_.rows(); }

 private:
  static RotationPower relative_rotation(const Eigen::MatrixXd& r0, const Eigen::MatrixXd& r1,
                                         double orthogonality) {
    RotationTolerance tolerance = tolerance_of(orthogonality);
    check_rotation(r0, tolerance, named_input("R0"));
    check_rotation(r1, tolerance, named_input("R1"));
    if (r0.rows() != r1.rows()) {
      throw InputError(named_input("R1"), "the matrix is " + std::to_string(r1.rows()) + "x" +
                                              std::to_string(r1.rows()) + " but R0 is " +
                                              std::to_string(r0.rows()) + "x" +
                                              std::to_string(r0.rows()) +
                                              "; expected both of the same dimension");
    }
    // R₁·R₀ᵀ of two rotations within the tolerance is within about twice of it (as the CLI).
    tolerance.orthogonality *= 3;
    return RotationPower(r1 * r0.transpose(), tolerance);
  }

  Eigen::MatrixXd r0_;
  RotationPower relative_;
};

// keys: a sequence of (t, R) pairs → the PosePath of `ndrender interp rotation --keys`.
PosePath pose_path_of(const py::sequence& keys, const std::string& method_name) {
  const auto method = parse_rotation_interpolation(method_name);
  if (!method) {
    throw InputError("method: unknown method '" + printable(method_name) +
                     "'; expected geodesic, catmull-rom or bspline");
  }
  if (py::len(keys) == 0) {
    throw InputError("keys: the list of keys is empty; expected at least one (t, R) pair");
  }
  std::vector<PoseKey> pose_keys;
  for (std::size_t i = 0; i < py::len(keys); ++i) {
    const std::string name = "keys[" + std::to_string(i) + "]";
    const py::object key = keys[i];
    if (!py::isinstance<py::sequence>(key) || py::len(key) != 2) {
      throw py::type_error(name + ": expected a (t, R) pair");
    }
    const double t = key[py::int_(0)].cast<double>();
    const Eigen::MatrixXd r = key[py::int_(1)].cast<Eigen::MatrixXd>();
    check_rotation(r, RotationTolerance{}, named_input(name));
    if (!pose_keys.empty() && r.rows() != pose_keys.front().pose.rotation.rows()) {
      throw InputError(named_input(name),
                       "the matrix is " + std::to_string(r.rows()) + "x" +
                           std::to_string(r.rows()) + " but keys[0] is " +
                           std::to_string(pose_keys.front().pose.rotation.rows()) +
                           "; expected every key of the same dimension");
    }
    pose_keys.push_back({t, Pose{r, Eigen::VectorXd::Zero(r.rows())}});
  }
  return PosePath(std::move(pose_keys), *method);
}

const char* const kRotationPowerDoc = R"(R^x for a rotation R in SO(n) and any real x (paper §2).

R is decomposed once into its real Schur form R = R'' R'(θ) R''ᵀ (eqs. 9-12); every power is then
R^x = R'' R'(xθ) R''ᵀ (eq. 8), one n×n product. Half-turns (θ = π), where that form is not unique,
are paired into planes by a rule that depends only on the −1 eigenspace.

RotationPower(R, tolerance=1e-9, method="symmetric-eigen")
  R          an (n, n) array-like of floats; raises RotationError unless it is in SO(n) to within
             max|RᵀR − I| ≤ tolerance·n and det R = +1.
  method     "symmetric-eigen" (fast, the default) or "real-schur" (Eigen's RealSchur of R, as the
             paper computes it); both give the same powers to rounding.

An instance is immutable: it may be shared by threads.)";

}  // namespace

void bind_rotations(py::module_& m) {
  py::class_<RotationPower>(m, "RotationPower", kRotationPowerDoc)
      .def(py::init([](const Eigen::MatrixXd& r, double tolerance, const std::string& method) {
             return RotationPower(r, tolerance_of(tolerance), decomposition_named(method));
           }),
           py::arg("R"), py::arg("tolerance") = RotationTolerance{}.orthogonality,
           py::arg("method") = "symmetric-eigen")
      .def(
          "power",
          [](const RotationPower& p, const py::object& x) -> py::object {
            if (is_plain_number(x)) return py::cast(p.power(x.cast<double>()));
            const Eigen::Index n = p.dim();
            return matrices_at(samples_of(x, "x", double(n) * n), n, n,
                               [&](double v) { return p.power(v); });
          },
          py::arg("x"),
          "R^x (eq. 8) as an (n, n) array; x may be an array of shape S, giving shape S + (n, n).\n"
          "x = 0 gives I, x = 1 gives R; other x interpolate or extrapolate.")
      .def(
          "apply_power",
          [](const RotationPower& p, const py::object& x, const Eigen::MatrixXd& points) {
            if (points.rows() != p.dim()) {
              throw InputError("points: " + std::to_string(points.rows()) + " rows; expected " +
                               std::to_string(p.dim()) + " (one column per n-D point)");
            }
            return matrices_at(samples_of(x, "x", double(points.size())), points.rows(),
                               points.cols(), [&](double v) { return p.apply_power(v, points); });
          },
          py::arg("x"), py::arg("points"),
          "R^x · points for an (n, m) array whose columns are points, without forming R^x when\n"
          "that is cheaper. x may be an array of shape S, giving shape S + (n, m).")
      .def("log", &RotationPower::log,
           "The principal logarithm: the skew-symmetric L with exp(L) = R and R^x = exp(xL).")
      .def_property_readonly("dim", &RotationPower::dim, "n")
      .def_property_readonly("angles", &RotationPower::angles,
                             "θ: the floor(n/2) plane angles, in (−π, π]; the rotating planes "
                             "first (generic, then half-turns), then the fixed ones (θ = 0).")
      .def_property_readonly("basis", &RotationPower::basis,
                             "R'' (n, n), orthonormal: plane j is spanned by columns 2j and 2j+1.")
      .def_property_readonly("rotating_planes", &RotationPower::rotating_planes,
                             "How many planes have θ ≠ 0.")
      .def("__repr__", [](const RotationPower& p) {
        return "<ndrender.RotationPower n=" + std::to_string(p.dim()) +
               ", rotating planes=" + std::to_string(p.rotating_planes()) + ">";
      });

  py::class_<PoseInterpolation>(m, "PoseInterpolation",
                                "R_x = (R1·R0ᵀ)^x · R0 (eq. 13), decomposed once; call it with x.")
      .def(py::init<const Eigen::MatrixXd&, const Eigen::MatrixXd&, double>(), py::arg("R0"),
           py::arg("R1"), py::arg("tolerance") = RotationTolerance{}.orthogonality)
      .def(
          "__call__",
          [](const PoseInterpolation& p, const py::object& x) {
            const Eigen::Index n = p.dim();
            return matrices_at(samples_of(x, "x", double(n) * n), n, n,
                               [&](double v) { return p.at(v); });
          },
          py::arg("x"), "R_x; x may be an array of shape S, giving shape S + (n, n).");

  m.def(
      "pose_interp",
      [](const Eigen::MatrixXd& r0, const Eigen::MatrixXd& r1, const py::object& x,
         double tolerance) {
        const PoseInterpolation p(r0, r1, tolerance);
        const Eigen::Index n = p.dim();
        return matrices_at(samples_of(x, "x", double(n) * n), n, n,
                           [&](double v) { return p.at(v); });
      },
      py::arg("R0"), py::arg("R1"), py::arg("x"),
      py::arg("tolerance") = RotationTolerance{}.orthogonality,
      R"(R_x = (R1·R0ᵀ)^x · R0, the paper's eq. 13: the SO(n) geodesic from R0 (x = 0) to R1 (x = 1).

The same numbers as `ndrender interp rotation --from R0 --to R1 --at x`. x may be an array of
shape S, giving shape S + (n, n). Raises RotationError unless both are rotations. To evaluate
many x for one pair, PoseInterpolation(R0, R1) decomposes once.)");

  py::class_<PosePath>(m, "RotationSpline", R"(A rotation as a function of time through keys.

RotationSpline(keys, method="catmull-rom")
  keys    a sequence of (t, R) pairs with strictly increasing t and R in SO(n).
  method  "geodesic" (the paper's eq. 13 between neighbouring keys), "catmull-rom" (C¹, through
          the keys) or "bspline" (C², approximating; through the first and last key).

spline(t) is the rotation at t (held before the first key and after the last); t may be an array
of shape S, giving shape S + (n, n). The same numbers as
`ndrender interp rotation --keys K.json --at t --method M`. Immutable: may be shared by threads.)")
      .def(py::init(&pose_path_of), py::arg("keys"), py::arg("method") = "catmull-rom")
      .def(
          "__call__",
          [](const PosePath& path, const py::object& t) {
            const Eigen::Index n = path.keys().front().pose.rotation.rows();
            return matrices_at(samples_of(t, "t", double(n) * n), n, n,
                               [&](double v) { return path.at(v).rotation; });
          },
          py::arg("t"))
      .def_property_readonly("method",
                             [](const PosePath& path) { return to_string(path.method()); })
      .def_property_readonly("times", [](const PosePath& path) {
        std::vector<double> times;
        for (const PoseKey& k : path.keys()) times.push_back(k.time);
        return times;
      });

  m.def(
      "nearest_rotation", [](const Eigen::MatrixXd& r) { return nearest_rotation(r); },
      py::arg("M"),
      "The rotation nearest to M in the Frobenius norm (polar decomposition, via SVD), to repair\n"
      "a matrix that is slightly off. Raises RotationError if M is not square, not finite, or its\n"
      "nearest orthogonal matrix is a reflection.");
  m.def(
      "check_rotation",
      [](const Eigen::MatrixXd& r, double tolerance) {
        check_rotation(r, tolerance_of(tolerance));
      },
      py::arg("M"), py::arg("tolerance") = RotationTolerance{}.orthogonality,
      "Returns None if M is in SO(n) (eq. 1: MᵀM = I to max|MᵀM − I| ≤ tolerance·n, det M = +1);\n"
      "raises RotationError otherwise, with .kind and, for a matrix that is not orthogonal,\n"
      ".residual = max|MᵀM − I|.");
  m.def(
      "rotation_exp",
      [](const Eigen::MatrixXd& l) {
        if (l.rows() == 0 || l.rows() != l.cols()) {
          throw InputError("L: the matrix is " + std::to_string(l.rows()) + "x" +
                           std::to_string(l.cols()) + "; expected a square, non-empty matrix");
        }
        return rotation_exp(l);
      },
      py::arg("L"), "exp(L) of a skew-symmetric matrix: the inverse of RotationPower(R).log().");
}

}  // namespace ndr::python
