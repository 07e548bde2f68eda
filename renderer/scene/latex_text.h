#pragma once
// latex_text: which overlay texts LaTeX typesets, and the check that keeps such a text TeX and
// nothing more. With "latex" on (the default), a text holding a `$` that no backslash escapes is
// LaTeX: the whole text is typeset (text mode, with mathematics between the dollars); `\$` is a
// literal dollar, in plain text as in LaTeX. With "latex": false every character is plain text.
//
// A scene's LaTeX is hostile input, typeset by `latex -no-shell-escape` in a private folder. The
// check refuses, as an InputError at the text's key:
//  - a control word (\ and letters) whose name holds, in any case, one of: input, include, open,
//    close, read, write, immediate, shell, file, special, pdf, code (\catcode, \lccode,
//    \mathcode, …), csname, scantokens, makeat, every (\everyeof, …), output, font, shipout,
//    documentclass, loadclass, usepackage, requirepackage; or whose name starts with lua, or is
//    batchmode, nonstopmode, scrollmode, errorstopmode, dump, jobname or endinput — so nothing
//    reads or writes a file, runs a program, changes how TeX reads characters, or builds a
//    control sequence's name (which could spell any of these);
//  - TeX's ^^ notation (^^69 is i: it could spell a refused name);
//  - \begin{document} and \end{document};
//  - braces that do not pair up (a `}` could close the box each text is typeset in), and an odd
//    number of dollars.
// The preamble ("latex_preamble") takes the same check, except that a line may be
// \usepackage[options]{names}, with names and options of letters, digits and - _ = , . : and
// spaces: packages of the TeX installation, never a path.

#include <ndrender/core/error.h>

#include <string>
#include <string_view>

namespace ndr {

// Whether LaTeX typesets `text` (latex on and an unescaped dollar in it).
bool is_latex_text(std::string_view text, bool latex);

// The text drawn when LaTeX does not typeset it: with latex on, each `\$` becomes `$`.
std::string plain_text(std::string_view text, bool latex);

// Throws InputError at `where`: "<what> \"…\" <problem>; expected …" for a LaTeX text the check
// above refuses.
void check_latex_text(std::string_view text, const SourceLocation& where, const std::string& what);

// The same for the preamble.
void check_latex_preamble(std::string_view preamble, const SourceLocation& where);

}  // namespace ndr
