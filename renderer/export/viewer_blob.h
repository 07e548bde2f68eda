#pragma once
// ViewerBlob: the HTML viewer's data as one compressed, base64-encoded block (html_exporter.h).
//
// Arrays go into one binary section, each at a multiple of 8 bytes so that the page views it in
// place as a typed array (Float64Array, Float32Array, Uint32Array, Uint16Array, Uint8Array; little
// endian, as every platform ndrender builds for); the JSON describing the scene refers to each as
// {"at": byte offset, "n": element count}. The block is
//   u32 JSON length L · the JSON (UTF-8) · zero padding to a multiple of 8 · the binary section,
// compressed with zlib (RFC 1950, which the browser's DecompressionStream("deflate") reads) and
// written as base64.

#include <Eigen/Dense>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ndr {

class ViewerBlob {
 public:
  // Adds `values` to the binary section; returns the JSON reference to them.
  template <class T>
  nlohmann::ordered_json add(const std::vector<T>& values) {
    return add_bytes(values.data(), values.size() * sizeof(T), values.size());
  }
  // A matrix as its row-major float64 values.
  nlohmann::ordered_json add_matrix(const Eigen::MatrixXd& m);

  // The whole block for `json` (which holds the references), compressed and in base64.
  std::string encode(const nlohmann::ordered_json& json) const;

 private:
  nlohmann::ordered_json add_bytes(const void* data, std::size_t bytes, std::size_t count);
  std::vector<std::uint8_t> binary_;
};

}  // namespace ndr
