#pragma once
// base64: binary data as text (RFC 4648 §4, the standard alphabet with '=' padding), for data
// embedded in a text file, such as the arrays of the HTML viewer (html_exporter.h), which the page
// decodes with the browser's atob() into typed arrays. Every 3 bytes become 4 characters.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ndr {

std::string base64_encode(std::span<const std::uint8_t> bytes);

// The bytes of `values` as they are in memory (little-endian on every platform ndrender builds
// for, as typed arrays read them in the browser).
template <class T>
std::string base64_of(const std::vector<T>& values) {
  return base64_encode(std::span<const std::uint8_t>(
      reinterpret_cast<const std::uint8_t*>(values.data()), values.size() * sizeof(T)));
}

}  // namespace ndr
