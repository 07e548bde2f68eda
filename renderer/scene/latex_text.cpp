#include <ndrender/core/ascii_lower.h>
#include <ndrender/scene/latex_text.h>

#include <array>
#include <cctype>

namespace ndr {

namespace {

// Refused wherever they occur in a control word's name, and as whole names.
constexpr std::array<std::string_view, 23> kRefusedParts = {
    "input",     "include",       "open",      "close",      "read",          "write",
    "immediate", "shell",         "file",      "special",    "pdf",           "code",
    "csname",    "scantokens",    "makeat",    "every",      "output",        "font",
    "shipout",   "documentclass", "loadclass", "usepackage", "requirepackage"};
constexpr std::array<std::string_view, 8> kRefusedNames = {
    "batchmode", "nonstopmode", "scrollmode", "errorstopmode",
    "dump",      "jobname",     "endinput",   "directlua"};

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// What is wrong with `text` as TeX, or "" (allow_packages: \usepackage{…} lines pass).
std::string tex_problem(std::string_view text, bool allow_packages) {
  int depth = 0, dollars = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '^' && i + 1 < text.size() && text[i + 1] == '^')
      return "holds ^^ (TeX's character-code notation)";
    if (c == '{') ++depth;
    if (c == '}' && --depth < 0) return "closes a brace it did not open";
    if (c == '$') ++dollars;
    if (c != '\\' || i + 1 >= text.size()) continue;
    if (!is_letter(text[i + 1])) {
      ++i;  // a control symbol: \$, \{, \\, …
      continue;
    }
    std::size_t end = i + 1;
    while (end < text.size() && is_letter(text[end])) ++end;
    const std::string name = ascii_lower(std::string(text.substr(i + 1, end - i - 1)));
    const bool package = allow_packages && name == "usepackage";
    for (const std::string_view part : kRefusedParts)
      if (!package && name.find(part) != std::string::npos)
        return "uses \\" + name + ", which LaTeX text here may not (it names \"" +
               std::string(part) + "\")";
    for (const std::string_view refused : kRefusedNames)
      if (name == refused || name.rfind("lua", 0) == 0)
        return "uses \\" + name + ", which LaTeX text here may not";
    if ((name == "begin" || name == "end") && text.substr(end, 10) == "{document}")
      return "uses \\" + name + "{document}";
    i = end - 1;
  }
  if (depth != 0) return "leaves a brace open";
  if (dollars % 2 != 0) return "has an unpaired $";
  return "";
}

bool is_package_text(std::string_view s) {
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '=' ||
          c == ',' || c == '.' || c == ':' || c == ' '))
      return false;
  return true;
}

// Whether `line` is \usepackage[options]{names} with plain names and options.
bool is_package_line(std::string_view line) {
  constexpr std::string_view kHead = "\\usepackage";
  if (line.substr(0, kHead.size()) != kHead) return false;
  std::string_view rest = line.substr(kHead.size());
  if (!rest.empty() && rest.front() == '[') {
    const std::size_t close = rest.find(']');
    if (close == std::string_view::npos || !is_package_text(rest.substr(1, close - 1)))
      return false;
    rest = rest.substr(close + 1);
  }
  while (!rest.empty() && rest.back() == ' ') rest.remove_suffix(1);
  return rest.size() >= 3 && rest.front() == '{' && rest.back() == '}' &&
         is_package_text(rest.substr(1, rest.size() - 2));
}

}  // namespace

bool is_latex_text(std::string_view text, bool latex) {
  if (!latex) return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\')
      ++i;
    else if (text[i] == '$')
      return true;
  }
  return false;
}

std::string plain_text(std::string_view text, bool latex) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (latex && text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '$') continue;
    out += text[i];
  }
  return out;
}

void check_latex_text(std::string_view text, const SourceLocation& where, const std::string& what) {
  const std::string problem = tex_problem(text, false);
  if (problem.empty()) return;
  throw InputError(where, what + " \"" + printable(text, 60) + "\" " + problem +
                              "; expected LaTeX that only typesets (scenes/README.md, Mathematics "
                              "in text)");
}

void check_latex_preamble(std::string_view preamble, const SourceLocation& where) {
  std::size_t start = 0;
  while (start <= preamble.size()) {
    std::size_t end = preamble.find('\n', start);
    if (end == std::string_view::npos) end = preamble.size();
    std::string_view line = preamble.substr(start, end - start);
    while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
    const bool package = line.substr(0, 11) == "\\usepackage";
    if (package && !is_package_line(line))
      throw InputError(where, "the LaTeX preamble's line \"" + printable(line, 60) +
                                  "\" is not \\usepackage[options]{names}; expected package "
                                  "names of letters, digits, - and _");
    const std::string problem = tex_problem(line, package);
    if (!problem.empty())
      throw InputError(where, "the LaTeX preamble's line \"" + printable(line, 60) + "\" " +
                                  problem + "; expected \\usepackage{…} lines and definitions");
    start = end + 1;
  }
}

}  // namespace ndr
