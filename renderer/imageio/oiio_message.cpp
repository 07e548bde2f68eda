#include <ndrender/core/error.h>
#include <ndrender/imageio/oiio_message.h>

namespace ndr {

std::string oiio_message(const std::string& text) {
  std::string line;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string part = text.substr(start, end - start);
    if (!part.empty()) line += (line.empty() ? "" : "; ") + part;
    start = end + 1;
  }
  return line.empty() ? std::string("unknown error") : printable(line, 240);
}

}  // namespace ndr
