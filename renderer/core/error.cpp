#include "core/error.h"

namespace ndr {

std::string SourceLocation::to_string() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  if (!json_path.empty()) s += ": " + json_path;
  return s;
}

InputError::InputError(const SourceLocation& where, const std::string& message)
    : Error(ExitCode::kBadInput, where.to_string() + ": " + message), where_(where) {}

}  // namespace ndr
