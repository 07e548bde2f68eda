#pragma once
// A number as it goes into a message: printf's %g with `significant_digits` digits ("0.5",
// "1e+09", "nan"), the same text an std::ostream prints by default for 6 digits.

#include <string>

namespace ndr {

std::string number_text(double value, int significant_digits = 6);

}  // namespace ndr
