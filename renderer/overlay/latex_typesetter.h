#pragma once
// latex_typesetter: the scene's LaTeX texts (scene/latex_text.h) as outlines (latex_paths.h),
// through the system's `latex` and `dvisvgm --no-fonts`, as Manim does, with only the Debian
// packages texlive-latex-base and dvisvgm: no standalone or preview package.
//
// All texts not yet typeset (in this process, or in the disk cache: latex_cache.h) go into ONE
// document, one page each:
//     \documentclass{article} \usepackage{amsmath} <preamble> \pagestyle{empty}
//     \begin{document}
//     \typeout{NDR-BEGIN:i}\setbox0\hbox{<text i>}\typeout{NDR-BOX:i:\the\wd0,…}\shipout\box0 …
// so page i is text i's box, shipped at the DVI origin, and the log states its width, height and
// depth (latex_paths.h turns those into the baseline). latex runs with -interaction=nonstopmode
// -halt-on-error -no-shell-escape, then dvisvgm --no-fonts --bbox=min on every page. Both run
// with an argument vector (no shell), in a private folder made by mkdtemp and removed after, with
// stdin /dev/null, their messages in an anonymous memory file, an environment of PATH, HOME (the
// folder), openin_any=p and openout_any=p (kpathsea refuses absolute and parent paths),
// max_print_line=1000 and LC_ALL=C, and a time limit of 60 s each (then killed with their process
// group).
//
// Errors, one line each:
//  - latex or dvisvgm not on PATH (NDRENDER_LATEX, NDRENDER_DVISVGM override): InputError at the
//    first text's key naming the packages, and "latex": false as the way out;
//  - a LaTeX error: InputError at the key of the text typeset when it happened (the last
//    NDR-BEGIN in the log), with LaTeX's first line starting "!";
//  - anything else (a tool killed, out of time, an SVG the parser refuses): OutputError (exit 3).

#include <ndrender/core/error.h>
#include <ndrender/overlay/latex_paths.h>

#include <memory>
#include <string>
#include <vector>

namespace ndr {

struct LatexJob {
  std::string text;
  SourceLocation where;
  std::string what;  // "the label", for messages
};

// Typesets the jobs' texts that neither this process nor the disk cache holds, in one run.
// Thread-safe. Throws as above.
void typeset_latex(const std::vector<LatexJob>& jobs, const std::string& preamble);

// The text's outlines: from this process's memory, else typeset_latex({job}, preamble).
std::shared_ptr<const LatexPaths> latex_paths(const LatexJob& job, const std::string& preamble);

// For tests of the disk cache: how many times this process has run latex, and forgetting what it
// typeset (so the next request reads the disk cache).
int latex_runs();
void forget_typeset_texts();

}  // namespace ndr
