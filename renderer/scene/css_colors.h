#pragma once
// CSS named colours: the 148 named colours of CSS Color Module Level 4 (§6.1 "Named Colors"),
// each an sRGB colour 0xRRGGBB, looked up without regard to ASCII case ("Red", "red" and "RED"
// are #ff0000). The list holds the grey/gray spellings both (gray, grey, darkgray, darkgrey, …),
// so it has 148 names for 139 distinct colours. "transparent" (CSS's transparent black) is not a
// named colour here: scene colours have no alpha (opacity keys set that).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace ndr {

struct CssNamedColor {
  std::string_view name;  // lower case
  std::uint32_t rgb = 0;  // 0xRRGGBB, sRGB
};

// Every named colour, in alphabetical order.
std::span<const CssNamedColor> css_named_colors();

// The colour named `name` (any ASCII case), or nullopt.
std::optional<std::uint32_t> css_named_color(std::string_view name);

// For an unknown colour name: " (did you mean \"<nearest name>\"?)", "; scene colours have no
// alpha: use an opacity" for "transparent", or "" when no name is near.
std::string css_color_hint(std::string_view name);

}  // namespace ndr
