#include <ndrender/core/number_text.h>

#include <cmath>
#include <cstdio>

namespace ndr {

std::string number_text(double value, int significant_digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  return buffer;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024 && u < 6) {
    bytes /= 1024;
    ++u;
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer,
                u == 0       ? "%.0f %s"
                : bytes < 10 ? "%.1f %s"
                             : "%.0f %s",
                bytes, units[u]);
  return buffer;
}

std::string format_count(double count) {
  if (count >= 1e18) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", count);
    return buffer;
  }
  std::string digits = std::to_string(static_cast<unsigned long long>(std::llround(count)));
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return out;
}

}  // namespace ndr
