#include <ndrender/core/input_errors.h>

#include <algorithm>
#include <limits>
#include <tuple>

namespace ndr {

InputErrors::InputErrors(std::vector<InputError> errors, std::size_t found)
    : InputError(errors.front()), errors_(std::move(errors)), found_(found) {}

namespace {

// The place of an error in the text: line, then column; no line sorts after every line.
std::tuple<int, int> text_order(const InputError& e) {
  const SourceLocation& w = e.where();
  return {w.line > 0 ? w.line : std::numeric_limits<int>::max(), w.column};
}

}  // namespace

void InputErrorList::add_current() {
  const std::exception_ptr thrown = std::current_exception();
  try {
    std::rethrow_exception(thrown);
  } catch (const InputError& e) {
    keep(e, thrown);
  }
}

void InputErrorList::add(const InputError& error) { keep(error, std::make_exception_ptr(error)); }

void InputErrorList::keep(const InputError& error, std::exception_ptr thrown) {
  const std::size_t order = found_++;
  const auto before = [](const Entry& a, const Entry& b) {
    return std::tuple_cat(text_order(a.error), std::tuple{a.order}) <
           std::tuple_cat(text_order(b.error), std::tuple{b.order});
  };
  Entry entry{error, std::move(thrown), order};
  if (kept_.size() == kMaxReportedErrors && !before(entry, kept_.back())) return;
  kept_.insert(std::upper_bound(kept_.begin(), kept_.end(), entry, before), std::move(entry));
  if (kept_.size() > kMaxReportedErrors) kept_.pop_back();
}

std::vector<InputError> InputErrorList::errors() const {
  std::vector<InputError> out;
  for (const Entry& e : kept_) out.push_back(e.error);
  return out;
}

void InputErrorList::throw_if_any() const {
  if (found_ == 0) return;
  if (found_ == 1) std::rethrow_exception(kept_.front().thrown);
  throw InputErrors(errors(), found_);
}

}  // namespace ndr
