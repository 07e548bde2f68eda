#pragma once
// How ndrender's C++ errors (core/error.h) reach Python: one exception class each, defined in
// ndrender/errors.py, with the fields of the CLI's error line kept apart.
//
//   ndr::InputError     → ndrender.InputError (a ValueError): .file, .line, .column, .pointer,
//                         .message (None where unknown); str(e) is the CLI's line after
//                         "ndrender: error: " (made printable and cut as cli/message.h does;
//                         .file and .pointer are kept as they are, as data).
//   ndr::RotationError  → ndrender.RotationError (an InputError) with .residual and .kind.
//   SceneInputError     → ndrender.SceneError (an InputError): any bad input met while loading,
//                         building or rendering a scene (a key that is no rotation included).
//   ndr::OutputError    → ndrender.OutputError (an OSError): .message without the file.
//   other ndr::Error    → ndrender.Error, the base of them all.

#include <ndrender/core/error.h>
#include <pybind11/pybind11.h>

#include <string>
#include <utility>

namespace ndr::python {

// An InputError met on the way from a scene to its frames; see as_scene_error.
class SceneInputError : public InputError {
 public:
  explicit SceneInputError(const InputError& error) : InputError(error) {}
};

// A Python value's type name ("float"), and its repr made printable and cut at 60 characters,
// for TypeErrors: "frame: 0.5 is a float".
std::string type_name(const pybind11::handle& value);
std::string shown(const pybind11::handle& value);

// Registers the translator above with pybind11 (once, at import).
void register_error_translator();

// Runs f(), turning any InputError it throws into a SceneInputError.
template <class F>
decltype(auto) as_scene_error(F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const SceneInputError&) {
    throw;
  } catch (const InputError& error) {
    throw SceneInputError(error);
  }
}

}  // namespace ndr::python
