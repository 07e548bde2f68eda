#pragma once
// font_family: the file of a font family named by a scene's "font", through fontconfig.
// FcFontMatch never fails — asked for any name it returns its best substitute (DejaVu Sans) — so
// the family it returns is compared with the one asked for, without regard to ASCII case: a
// family fontconfig does not have is an error naming it, never a silent substitute. The regular
// style is asked for (weight regular, roman slant).

#include <optional>
#include <string>

namespace ndr {

struct FontFile {
  std::string path;
  int index = 0;       // the face in a collection
  std::string family;  // as fontconfig spells it
};

// The family's file, or nullopt when fontconfig has no such family.
std::optional<FontFile> find_font_family(const std::string& family);

}  // namespace ndr
