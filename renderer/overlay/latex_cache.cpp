#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/overlay/latex_cache.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ndr {

namespace fs = std::filesystem;

namespace {

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash) {
  for (const unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace

fs::path latex_cache_folder() {
  if (const char* dir = std::getenv("NDRENDER_CACHE_DIR"); dir && *dir)
    return fs::path(dir) / "latex";
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "ndrender" / "latex";
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : "/tmp") / ".cache" / "ndrender" / "latex";
}

std::string latex_cache_key(const std::string& text, const std::string& preamble,
                            const std::string& fingerprint) {
  // Lengths first, so that no two different triples hash the same bytes.
  const std::string bytes = std::to_string(text.size()) + ":" + text +
                            std::to_string(preamble.size()) + ":" + preamble + fingerprint;
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx",
                static_cast<unsigned long long>(fnv1a(bytes, 14695981039346656037ull)),
                static_cast<unsigned long long>(fnv1a(bytes, 0x6c62272e07bb0142ull)));
  return out;
}

std::optional<LatexPaths> read_latex_cache(const std::string& key) {
  std::error_code ec;
  const fs::path file = latex_cache_folder() / (key + ".svg");
  const auto size = fs::file_size(file, ec);
  if (ec || size > kMaxSvgBytes + 200) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string entry = s.str();
  const std::size_t newline = entry.find('\n');
  if (!in || newline == std::string::npos) return std::nullopt;
  double w = 0, h = 0, d = 0;
  char tail = 0;
  const std::string head = entry.substr(0, newline);
  if (std::sscanf(head.c_str(), "ndrender-latex 1 %lf %lf %lf%c", &w, &h, &d, &tail) != 3)
    return std::nullopt;
  if (!(w >= 0 && w < 1e5 && h >= 0 && h < 1e5 && d >= 0 && d < 1e5)) return std::nullopt;
  return parse_latex_svg(std::string_view(entry).substr(newline + 1), w, h, d);
}

void write_latex_cache(const std::string& key, double width, double height, double depth,
                       const std::string& svg) {
  std::error_code ec;
  const fs::path folder = latex_cache_folder();
  fs::create_directories(folder, ec);
  if (ec) return;
  char head[128];
  std::snprintf(head, sizeof head, "ndrender-latex 1 %.17g %.17g %.17g\n", width, height, depth);
  try {
    write_file_atomically(folder / (key + ".svg"), std::string(head) + svg);
  } catch (const Error&) {
    // No cache: the text is typeset again next time.
  }
}

}  // namespace ndr
