#pragma once
// latex_cache: typeset texts kept on disk, so that a scene's LaTeX is run once per machine. An
// entry is named by the 128-bit hash (two FNV-1a 64-bit hashes with different offsets, in hex) of
// the text, the preamble and the tools' fingerprint (the resolved paths, sizes and modification
// times of latex and dvisvgm, so an upgraded TeX is a new entry, without running the tools to ask
// their versions). The folder is $NDRENDER_CACHE_DIR/latex when that is set, else
// $XDG_CACHE_HOME/ndrender/latex, else ~/.cache/ndrender/latex.
//
// An entry is "ndrender-latex 1 <width> <height> <depth>\n" and dvisvgm's SVG of the page, written
// to a temporary and renamed (core/atomic_file.h), so a reader never sees half an entry. An entry
// that does not read back (cut short, edited, not the parser's SVG: latex_paths.h) is ignored and
// typeset again. A cache that cannot be made or written is no error: the text is then typeset on
// every run.

#include <ndrender/overlay/latex_paths.h>

#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

// The cache's folder (not created).
std::filesystem::path latex_cache_folder();

// The key of a text typeset with `preamble` by the tools `fingerprint`.
std::string latex_cache_key(const std::string& text, const std::string& preamble,
                            const std::string& fingerprint);

// The entry's paths, or nullopt when there is none that reads back.
std::optional<LatexPaths> read_latex_cache(const std::string& key);

// Stores a page; failures are ignored.
void write_latex_cache(const std::string& key, double width, double height, double depth,
                       const std::string& svg);

}  // namespace ndr
