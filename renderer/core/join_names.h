#pragma once
// join_names: a list of names as it goes into a message, "a, b, c" (or with another separator).

#include <string>
#include <string_view>
#include <vector>

namespace ndr {

std::string join_names(const std::vector<std::string>& names, std::string_view separator = ", ");

}  // namespace ndr
