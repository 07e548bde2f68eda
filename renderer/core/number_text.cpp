#include "core/number_text.h"

#include <cstdio>

namespace ndr {

std::string number_text(double value, int significant_digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  return buffer;
}

}  // namespace ndr
