#include <fontconfig/fontconfig.h>
#include <ndrender/core/ascii_lower.h>
#include <ndrender/overlay/font_family.h>

#include <mutex>

namespace ndr {

std::optional<FontFile> find_font_family(const std::string& family) {
  static std::mutex mutex;  // fontconfig's configuration is not to be loaded twice at once
  const std::lock_guard lock(mutex);
  FcConfig* config = FcConfigGetCurrent();
  FcPattern* pattern = FcPatternCreate();
  FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
  FcPatternAddInteger(pattern, FC_WEIGHT, FC_WEIGHT_REGULAR);
  FcPatternAddInteger(pattern, FC_SLANT, FC_SLANT_ROMAN);
  FcConfigSubstitute(config, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(config, pattern, &result);
  FcPatternDestroy(pattern);
  if (!match) return std::nullopt;
  std::optional<FontFile> found;
  FcChar8* name = nullptr;
  FcChar8* file = nullptr;
  int index = 0;
  for (int i = 0; FcPatternGetString(match, FC_FAMILY, i, &name) == FcResultMatch; ++i) {
    if (ascii_lower(reinterpret_cast<const char*>(name)) != ascii_lower(family)) continue;
    if (FcPatternGetString(match, FC_FILE, 0, &file) != FcResultMatch) break;
    if (FcPatternGetInteger(match, FC_INDEX, 0, &index) != FcResultMatch) index = 0;
    found =
        FontFile{reinterpret_cast<const char*>(file), index, reinterpret_cast<const char*>(name)};
    break;
  }
  FcPatternDestroy(match);
  return found;
}

}  // namespace ndr
