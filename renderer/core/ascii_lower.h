#pragma once
// ascii_lower: a copy of a string with its ASCII letters in lower case (std::tolower in the "C"
// locale; other bytes, UTF-8 included, unchanged), for names compared without regard to case.

#include <algorithm>
#include <cctype>
#include <string>

namespace ndr {

inline std::string ascii_lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace ndr
