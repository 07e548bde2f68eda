#pragma once
// overlay_text: the one check for text that a scene (or its data) puts into a frame — titles,
// labels, axis names, legend entries. Such text is hostile input: it must be well-formed UTF-8,
// hold no control character (C0, DEL, C1, the line and paragraph separators, and the
// bidirectional embedding, override and isolate controls, which would reorder what is drawn),
// hold no noncharacter (U+FFFE, U+FFFF, U+FDD0 … U+FDEF and the last two of every plane, which
// cairo refuses when it draws text for a PNG, an SVG or a PDF), and be at most `max_chars` code
// points. It is drawn as it is; nothing in it is interpreted. Checked once, at load: no writer
// finds a problem with the text later.

#include <ndrender/core/error.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace ndr {

// The longest title or counter format, and the longest label, axis name or legend entry.
inline constexpr std::size_t kMaxTitleChars = 120;
inline constexpr std::size_t kMaxLabelChars = 40;

// Empty when `text` is acceptable; otherwise what is wrong ("holds the control character U+0009
// at character 4"), for a message.
std::string overlay_text_problem(std::string_view text, std::size_t max_chars);

// `text` as it may appear in a message: printable(text, 40), the refused characters escaped.
std::string overlay_text_echo(std::string_view text);

// Throws InputError at `where`: "<what> <problem>; expected …" when the text is not acceptable.
void check_overlay_text(std::string_view text, std::size_t max_chars, const SourceLocation& where,
                        const std::string& what);

}  // namespace ndr
