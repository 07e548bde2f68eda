#include "python_errors.h"

#include <ndrender/math/rotation_check.h>

#include <exception>
#include <string>

namespace ndr::python {

namespace py = pybind11;

namespace {

const char* rotation_error_kind(RotationError::Kind kind) {
  switch (kind) {
    case RotationError::Kind::kEmpty:
      return "empty";
    case RotationError::Kind::kNotSquare:
      return "not-square";
    case RotationError::Kind::kNonFinite:
      return "non-finite";
    case RotationError::Kind::kNotOrthogonal:
      return "not-orthogonal";
    case RotationError::Kind::kReflection:
      return "reflection";
  }
  return "unknown";
}

py::object error_class(const char* name) {
  return py::module_::import("ndrender.errors").attr(name);
}

// Sets the Python error to an instance of `cls` built with `args` and `kwargs`.
void raise(const py::object& cls, const py::tuple& args, const py::dict& kwargs) {
  const py::object instance = cls(*args, **kwargs);
  PyErr_SetObject(cls.ptr(), instance.ptr());
}

// An error's text as Python shows it: the CLI's message rules (printable, one line, at most
// kMaxMessageChars code points), so str(e) cannot carry an escape sequence to a terminal either.
py::str message_text(const std::string& text) {
  return py::str(printable_capped(text, kMaxMessageChars));
}

py::object optional_text(const std::string& s) {
  if (s.empty()) return py::none();
  return py::str(s);
}
py::object optional_number(int n) {
  if (n <= 0) return py::none();
  return py::int_(n);
}

py::dict location_fields(const InputError& e) {
  py::dict kwargs;
  const SourceLocation& where = e.where();
  kwargs["file"] = optional_text(where.file);
  kwargs["line"] = optional_number(where.line);
  kwargs["column"] = optional_number(where.column);
  kwargs["pointer"] = optional_text(where.json_path);
  kwargs["message"] = message_text(e.message());
  return kwargs;
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const SceneInputError& e) {
    raise(error_class("SceneError"), py::make_tuple(message_text(e.what())), location_fields(e));
  } catch (const RotationError& e) {
    py::dict kwargs = location_fields(e);
    kwargs["residual"] = e.residual();
    kwargs["kind"] = rotation_error_kind(e.kind());
    raise(error_class("RotationError"), py::make_tuple(message_text(e.what())), kwargs);
  } catch (const InputError& e) {
    raise(error_class("InputError"), py::make_tuple(message_text(e.what())), location_fields(e));
  } catch (const OutputError& e) {
    py::dict kwargs;
    kwargs["message"] = message_text(e.message());
    raise(error_class("OutputError"), py::make_tuple(message_text(e.what())), kwargs);
  } catch (const Error& e) {
    raise(error_class("Error"), py::make_tuple(message_text(e.what())), py::dict());
  }
}

}  // namespace

void register_error_translator() { py::register_exception_translator(&translate); }

std::string type_name(const pybind11::handle& value) {
  return pybind11::str(pybind11::type::of(value).attr("__name__")).cast<std::string>();
}

std::string shown(const pybind11::handle& value) {
  return printable(pybind11::repr(value).cast<std::string>(), 60);
}

}  // namespace ndr::python
