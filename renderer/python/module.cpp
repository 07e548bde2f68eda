// ndrender._core: the C++ half of the ndrender Python package (the package's __init__.py
// re-exports it with the pure-Python parts). Everything here calls ndrender_lib, the library the
// ndrender executable is built from.
#include <pybind11/pybind11.h>

#include "gaussian_bindings.h"
#include "python_errors.h"
#include "rotation_bindings.h"
#include "scene_bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "ndrender's library for Python: SO(n) powers, Gaussian interpolation, scenes.";
  m.attr("__version__") = NDRENDER_VERSION;
  ndr::python::register_error_translator();
  ndr::python::bind_rotations(m);
  ndr::python::bind_gaussians(m);
  ndr::python::bind_scenes(m);
}
