#include <ndrender/core/error.h>
#include <ndrender/core/image_limits.h>
#include <ndrender/core/number_text.h>

namespace ndr {

std::string image_size_problem(std::int64_t width, std::int64_t height) {
  const std::string size = std::to_string(width) + "×" + std::to_string(height);
  if (width < 1 || height < 1) return size + " pixels; width and height must be at least 1";
  // Doubles: width·height of two huge ints must not overflow before it is compared.
  const double pixels = double(width) * double(height);
  if (pixels <= kMaxImagePixels) return {};
  return size + " = " + format_count(pixels) + " pixels (a " + format_bytes(16.0 * pixels) +
         " float RGBA framebuffer); the limit is " + format_count(kMaxImagePixels) + " pixels";
}

void check_image_size(std::int64_t width, std::int64_t height, const char* what) {
  if (const std::string problem = image_size_problem(width, height); !problem.empty())
    throw InputError(std::string(what) + " is " + problem);
}

}  // namespace ndr
