#include "core/error.h"

namespace ndr {

std::string SourceLocation::to_string() const {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on `s += ":" + x`.
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  if (!json_path.empty()) s.append(": ").append(json_path);
  return s;
}

InputError::InputError(const SourceLocation& where, const std::string& message)
    : Error(ExitCode::kBadInput, where.to_string() + ": " + message), where_(where) {}

}  // namespace ndr
