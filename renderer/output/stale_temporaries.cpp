// StaleTemporaries (stale_temporaries.h): match AtomicFile's names (core/atomic_file.h's
// temporary_name_for), and the ".<stem>.<pid>.<n>.tmp<ext>" names that versions before mkstemp
// left.
#include <ndrender/core/atomic_file.h>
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

std::vector<std::filesystem::path> stale_temporaries(const std::filesystem::path& target) {
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const TemporaryName pattern = temporary_name_for(target);
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= pattern.prefix.size() + pattern.suffix.size() ||
        !name.starts_with(pattern.prefix) || !name.ends_with(pattern.suffix)) {
      continue;
    }
    // The middle must be AtomicFile's, so that frame_0007 never claims frame_0007b's files.
    const std::string middle = name.substr(
        pattern.prefix.size(), name.size() - pattern.prefix.size() - pattern.suffix.size());
    if (is_mkstemp_suffix(middle) || is_pid_and_counter(middle)) found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::optional<TemporaryOf> parse_temporary_name(const std::string& name) {
  const std::size_t tmp = name.rfind(".tmp");
  if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos) return std::nullopt;
  TemporaryOf of;
  of.extension = name.substr(tmp + 4);
  if (!of.extension.empty() && (of.extension[0] != '.' || of.extension.size() == 1 ||
                                of.extension.find('.', 1) != std::string::npos)) {
    return std::nullopt;
  }
  const std::string head = name.substr(1, tmp - 1);  // "<stem>.<random>" or "<stem>.<pid>.<n>"
  const std::size_t dot = head.rfind('.');
  if (dot == std::string::npos) return std::nullopt;
  if (dot > 0 && is_mkstemp_suffix(head.substr(dot + 1))) {
    of.stem = head.substr(0, dot);
    return of;
  }
  const std::size_t pid_dot = dot == 0 ? std::string::npos : head.rfind('.', dot - 1);
  if (pid_dot != std::string::npos && pid_dot > 0 && is_pid_and_counter(head.substr(pid_dot + 1))) {
    of.stem = head.substr(0, pid_dot);
    return of;
  }
  return std::nullopt;
}

}  // namespace ndr
