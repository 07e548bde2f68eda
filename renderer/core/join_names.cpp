#include <ndrender/core/join_names.h>

namespace ndr {

std::string join_names(const std::vector<std::string>& names, std::string_view separator) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += separator;
    s += names[i];
  }
  return s;
}

}  // namespace ndr
