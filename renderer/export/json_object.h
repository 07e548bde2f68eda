#pragma once
// json_object: a JSON object from key-value pairs, filled one key at a time (nlohmann's own
// initializer-list constructor trips GCC 12's -Warray-bounds false positives at -O3).

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <utility>

namespace ndr {

inline nlohmann::ordered_json json_object(
    std::initializer_list<std::pair<const char*, nlohmann::ordered_json>> members) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [key, value] : members) out[key] = value;
  return out;
}

}  // namespace ndr
