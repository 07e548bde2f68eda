// ViewerBlob: the viewer's arrays in one aligned binary section, compressed with zlib.
#include <ndrender/core/error.h>
#include <ndrender/export/base64.h>
#include <ndrender/export/json_object.h>
#include <ndrender/export/viewer_blob.h>
#include <zlib.h>

#include <cstring>

namespace ndr {

nlohmann::ordered_json ViewerBlob::add_bytes(const void* data, std::size_t bytes,
                                             std::size_t count) {
  const std::size_t at = binary_.size();
  binary_.resize(at + (bytes + 7) / 8 * 8, 0);
  if (bytes > 0) std::memcpy(binary_.data() + at, data, bytes);
  return json_object({{"at", at}, {"n", count}});
}

nlohmann::ordered_json ViewerBlob::add_matrix(const Eigen::MatrixXd& m) {
  std::vector<double> rows(static_cast<std::size_t>(m.size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) rows[i * m.cols() + j] = m(i, j);
  return add(rows);
}

std::string ViewerBlob::encode(const nlohmann::ordered_json& json) const {
  const std::string text = json.dump();
  const auto length = static_cast<std::uint32_t>(text.size());
  std::vector<std::uint8_t> block(4 + (text.size() + 4 + 7) / 8 * 8 - 4, 0);
  std::memcpy(block.data(), &length, 4);
  std::memcpy(block.data() + 4, text.data(), text.size());
  block.insert(block.end(), binary_.begin(), binary_.end());
  uLongf size = compressBound(static_cast<uLong>(block.size()));
  std::vector<std::uint8_t> packed(size);
  if (compress2(packed.data(), &size, block.data(), static_cast<uLong>(block.size()), 6) != Z_OK)
    throw OutputError("export html: zlib could not compress the page's data");
  packed.resize(size);
  return base64_encode(packed);
}

}  // namespace ndr
