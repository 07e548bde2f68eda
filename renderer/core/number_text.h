#pragma once
// Numbers as they go into a message: number_text is printf's %g with `significant_digits` digits
// ("0.5", "1e+09", "nan"), the same text an std::ostream prints by default for 6 digits.

#include <string>

namespace ndr {

std::string number_text(double value, int significant_digits = 6);

// A size in bytes with a binary unit: "1.9 GiB", "731 MiB", "12 KiB".
std::string format_bytes(double bytes);
// A count with its digits in groups of three: "201 326 592" (thin spaces would be nicer, but
// terminals differ: plain spaces).
std::string format_count(double count);

}  // namespace ndr
