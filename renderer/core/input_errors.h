#pragma once
// InputErrors and InputErrorList: every error of one pass over an input, so that `ndrender check`
// reports them all at once instead of one per run. An error list keeps the kMaxReportedErrors
// first errors in the order of the text (by line, then column; errors without a line come last,
// in the order they were found) and counts the rest, so a file with a million bad values costs
// twenty messages, not a million.
//
// throw_if_any() throws the one error as it was thrown (a RotationError stays one), or, for two or
// more, an InputErrors: an InputError whose what() and where() are the first error's — so code
// that reports one error reports the first in the file — with the others in errors().

#include <ndrender/core/error.h>

#include <cstddef>
#include <exception>
#include <vector>

namespace ndr {

inline constexpr std::size_t kMaxReportedErrors = 20;

class InputErrors : public InputError {
 public:
  // `errors`: non-empty, in the order of the text; `found` ≥ errors.size().
  InputErrors(std::vector<InputError> errors, std::size_t found);
  const std::vector<InputError>& errors() const { return errors_; }
  std::size_t found() const { return found_; }  // all of them, shown or not

 private:
  std::vector<InputError> errors_;
  std::size_t found_;
};

class InputErrorList {
 public:
  // Records the InputError being handled (call it in a catch block).
  void add_current();
  void add(const InputError& error);
  bool empty() const { return found_ == 0; }
  std::size_t found() const { return found_; }
  // The errors kept, in the order of the text.
  std::vector<InputError> errors() const;
  // Nothing when empty; else the error (one) or an InputErrors (more).
  void throw_if_any() const;

 private:
  void keep(const InputError& error, std::exception_ptr thrown);

  struct Entry {
    InputError error;
    std::exception_ptr thrown;  // as thrown, to rethrow a lone error with its own type
    std::size_t order;          // among the errors found: ties and errors without a line
  };
  std::vector<Entry> kept_;
  std::size_t found_ = 0;
};

}  // namespace ndr
