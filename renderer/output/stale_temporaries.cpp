// StaleTemporaries (stale_temporaries.h): match AtomicFile's ".<stem>.XXXXXX.tmp<ext>" names, and
// the ".<stem>.<pid>.<n>.tmp<ext>" names that versions before mkstemp left.
#include <ndrender/output/stale_temporaries.h>

#include <algorithm>
#include <string>
#include <system_error>

namespace ndr {
namespace {

bool is_decimal(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// mkstemp's six random letters and digits.
bool is_mkstemp_suffix(const std::string& text) {
  return text.size() == 6 && std::all_of(text.begin(), text.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
         });
}

// The old "<pid>.<n>".
bool is_pid_and_counter(const std::string& text) {
  const std::size_t dot = text.find('.');
  return dot != std::string::npos && is_decimal(text.substr(0, dot)) &&
         is_decimal(text.substr(dot + 1));
}

}  // namespace

std::vector<std::filesystem::path> stale_temporaries(const std::filesystem::path& frame) {
  std::filesystem::path dir = frame.parent_path();
  if (dir.empty()) dir = ".";
  // Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string.
  std::string prefix(".");
  prefix += frame.stem().string();
  prefix += '.';
  std::string suffix(".tmp");
  suffix += frame.extension().string();
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
        !name.ends_with(suffix)) {
      continue;
    }
    // The middle must be AtomicFile's, so that frame_0007 never claims frame_0007b's files.
    const std::string middle =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (is_mkstemp_suffix(middle) || is_pid_and_counter(middle)) found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace ndr
