#pragma once
// StatedBounds: the bounds a piece of prose states, for checking the README's key tables and the
// messages' "expected …" phrases against the key table (scene_key_table.h). It reads the forms
// the scene documentation uses:
//   "0 … 64", "0 (none) … 3 (best)", "from 4 to 4096"   both bounds, inclusive
//   "0 ≤ s < 1", "0 < r ≤ 64"                              both, as written
//   "(0, 64]"                                              an interval
//   "±100000"                                              −N … N
//   "0 < low", "> 0", "≥ 1", "≤ 64", "at most 64"          one bound
// Numbers may group their digits by spaces ("1 000 000") and have a power ("2^62", "2⁶²", "10¹²").
// A bound stated twice is a problem (the prose is ambiguous).

#include <ndrender/scene/scene_key_table.h>

#include <cmath>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace ndr::test {

struct StatedBounds {
  std::optional<SceneKeyBound> low, high;
  std::vector<std::string> problems;
};

namespace stated_bounds_detail {

inline const std::string kNumber =
    "((?:−|-)?[0-9]+(?: [0-9]{3})*(?:\\.[0-9]+)?(?:\\^[0-9]+|(?:⁰|¹|²|³|⁴|⁵|⁶|⁷|⁸|⁹)+)?)";

inline double number_value(std::string s) {
  bool negative = false;
  if (s.rfind("−", 0) == 0) s = s.substr(std::string("−").size()), negative = true;
  if (s.rfind("-", 0) == 0) s = s.substr(1), negative = true;
  static const char* const kSuperscripts[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string digits, power;
  for (std::size_t i = 0; i < s.size();) {
    bool superscript = false;
    for (int d = 0; d < 10; ++d)
      if (s.compare(i, std::string(kSuperscripts[d]).size(), kSuperscripts[d]) == 0) {
        power += static_cast<char>('0' + d);
        i += std::string(kSuperscripts[d]).size();
        superscript = true;
      }
    if (superscript) continue;
    if (s[i] == '^') {
      power = s.substr(i + 1);
      break;
    }
    if (s[i] != ' ') digits += s[i];
    ++i;
  }
  double v = std::stod(digits);
  if (!power.empty()) v = std::pow(v, std::stod(power));
  return negative ? -v : v;
}

inline void set(std::optional<SceneKeyBound>& bound, double value, bool exclusive,
                const std::string& text, StatedBounds& out) {
  if (bound) out.problems.push_back("\"" + text + "\" states a bound twice");
  bound = SceneKeyBound{value, exclusive, false};
}

// Applies `pattern` to every match in `text`, erasing each match so that no other form reads it.
template <class Apply>
void each_match(std::string& text, const std::string& pattern, Apply apply) {
  const std::regex re(pattern);
  std::smatch m;
  while (std::regex_search(text, m, re)) {
    apply(m);
    text = m.prefix().str() + " ; " + m.suffix().str();
  }
}

}  // namespace stated_bounds_detail

inline StatedBounds stated_bounds(const std::string& prose) {
  using namespace stated_bounds_detail;
  StatedBounds out;
  std::string text = prose;
  const std::string n = kNumber, space = "\\s*", name = "[A-Za-z_]+";
  const auto value = [](const std::ssub_match& m) { return number_value(m.str()); };
  each_match(text, n + space + "(?:\\([^)]*\\)\\s*)?…" + space + n, [&](const std::smatch& m) {
    set(out.low, value(m[1]), false, prose, out);
    set(out.high, value(m[2]), false, prose, out);
  });
  each_match(text, "from " + n + " to " + n, [&](const std::smatch& m) {
    set(out.low, value(m[1]), false, prose, out);
    set(out.high, value(m[2]), false, prose, out);
  });
  each_match(text, n + space + "(≤|<)" + space + name + space + "(≤|<)" + space + n,
             [&](const std::smatch& m) {
               set(out.low, value(m[1]), m[2] == "<", prose, out);
               set(out.high, value(m[4]), m[3] == "<", prose, out);
             });
  each_match(text, "(\\(|\\[)" + n + ",\\s*" + n + "(\\)|\\])", [&](const std::smatch& m) {
    set(out.low, value(m[2]), m[1] == "(", prose, out);
    set(out.high, value(m[3]), m[4] == ")", prose, out);
  });
  each_match(text, "±" + space + n, [&](const std::smatch& m) {
    set(out.low, -value(m[1]), false, prose, out);
    set(out.high, value(m[1]), false, prose, out);
  });
  each_match(text, n + space + "(≤|<)" + space + name,
             [&](const std::smatch& m) { set(out.low, value(m[1]), m[2] == "<", prose, out); });
  each_match(text, "(>|≥|<|≤|at most)" + space + n, [&](const std::smatch& m) {
    const bool lower = m[1] == ">" || m[1] == "≥";
    set(lower ? out.low : out.high, value(m[2]), m[1] == ">" || m[1] == "<", prose, out);
  });
  return out;
}

}  // namespace ndr::test
