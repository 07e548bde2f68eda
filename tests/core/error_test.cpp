#include <gtest/gtest.h>
#include <ndrender/core/error.h>

#include <cstring>
#include <random>

namespace ndr {

TEST(SourceLocation, PrintsWhatIsKnown) {
  EXPECT_EQ((SourceLocation{"a.json", 3, 7, ""}).to_string(), "a.json:3:7");
  EXPECT_EQ((SourceLocation{"a.json", 3, 0, ""}).to_string(), "a.json:3");
  EXPECT_EQ((SourceLocation{"a.json", 0, 0, "/objects/0"}).to_string(), "a.json: /objects/0");
  EXPECT_EQ((SourceLocation{}).to_string(), "<input>");
}

TEST(InputError, MessageStartsWithWhere) {
  InputError e(SourceLocation{"s.json", 2, 5, ""}, "unknown key 'colour'");
  EXPECT_STREQ(e.what(), "s.json:2:5: unknown key 'colour'");
  EXPECT_EQ(e.code(), ExitCode::kBadInput);
  EXPECT_EQ(e.message(), "unknown key 'colour'");
}

// An error found without a place (in math code) is moved to one without editing its text, and
// moving it again replaces the place rather than adding a second one.
TEST(InputError, RelocatedKeepsTheMessageAndReplacesThePlace) {
  const InputError unplaced("key 1 does not come after the key before it");
  const InputError moved = unplaced.relocated(SourceLocation{"s.json", 4, 3, "/objects/0/keys"});
  EXPECT_STREQ(moved.what(),
               "s.json:4:3: /objects/0/keys: key 1 does not come after the key before it");
  EXPECT_EQ(moved.message(), unplaced.message());
  EXPECT_EQ(moved.where().line, 4);
  const InputError again = moved.relocated(SourceLocation{"t.json", 9, 1, ""});
  EXPECT_STREQ(again.what(), "t.json:9:1: key 1 does not come after the key before it");
  const InputError empty_place(SourceLocation{}, "m");
  EXPECT_STREQ(empty_place.relocated(SourceLocation{"u.json", 2, 0, ""}).what(), "u.json:2: m");
}

}  // namespace ndr

namespace ndr {
namespace {

TEST(Printable, EscapesControlCharactersSoAValueStaysOnOneLine) {
  EXPECT_EQ(printable("a\nb\tc\x1b[31m"), "a\\nb\\tc\\x1b[31m");
  EXPECT_EQ(printable("\x7f"), "\\x7f");
  EXPECT_EQ(printable("\xc2\x9b"
                      "2J"),
            "\\xc2\\x9b2J");                       // C1 CSI
  EXPECT_EQ(printable("\xff\xfe"), "\\xff\\xfe");  // not UTF-8
  EXPECT_EQ(printable("θ=π"), "θ=π");              // UTF-8 passes through
}

TEST(Printable, CutsLongValuesByCodePoints) {
  EXPECT_EQ(printable(std::string(200, 'k'), 80), std::string(80, 'k') + "…");
  EXPECT_EQ(printable("θθθθ", 2), "θθ…");
  EXPECT_EQ(printable(std::string(80, 'k'), 80), std::string(80, 'k'));
}

TEST(Printable, EscapesWhatReordersOrHidesTheTextAfterIt) {
  EXPECT_EQ(printable("a\u202Eb"), "a\\u202Eb");  // right-to-left override
  EXPECT_EQ(printable("\u2066\u2069\u200E\u200F\u061C"), "\\u2066\\u2069\\u200E\\u200F\\u061C");
  EXPECT_EQ(printable("a\u2028b\u2029"), "a\\u2028b\\u2029");  // line and paragraph separators
  EXPECT_EQ(printable("\uFFFE\uFDD0"), "\\uFFFE\\uFDD0");      // noncharacters
  EXPECT_EQ(printable("\xF4\x8F\xBF\xBF"), "\\u10FFFF");
  EXPECT_EQ(printable("\uFFFD\u00E9\u4E2D"), "\uFFFD\u00E9\u4E2D");  // ordinary text passes
}

TEST(Printable, EveryOutputIsPrintableWhateverTheBytes) {
  // The rule on other inputs: random bytes (mostly high bytes and controls) never leave a control
  // byte, an invalid sequence or a character of is_control_character() in printable()'s output.
  const unsigned seed = 7;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 random(seed);
  for (int k = 0; k < 2000; ++k) {
    std::string bytes;
    for (int i = 0; i < 24; ++i) {
      const unsigned r = random();
      bytes += static_cast<char>(r % 3 == 0 ? r % 0x20 : 0x80 | (r % 0x80));
      if (r % 7 == 0) bytes += "\xE2\x80\xAE";  // U+202E
    }
    const std::string out = printable(bytes, std::string::npos);
    for (std::size_t i = 0; i < out.size();) {
      const std::size_t n = utf8_sequence_length(out, i);
      ASSERT_GT(n, 0u) << out;
      const std::uint32_t c = utf8_code_point(out, i, n);
      ASSERT_FALSE(is_control_character(c) || is_noncharacter(c)) << out;
      i += n;
    }
  }
}

TEST(PrintableCapped, CutsAtTheLimitButNeverInsideAnEscape) {
  EXPECT_EQ(printable_capped("abc", 3), "abc");
  EXPECT_EQ(printable_capped("abcd", 3), "ab…");
  EXPECT_EQ(printable_capped("a\x1b[2J", 4), "a…");  // \x1b is four characters: not cut inside
  EXPECT_EQ(printable_capped("a\x1b[2J", 6), "a\\x1b…");
  EXPECT_EQ(printable_capped(std::string(3'000'000, 'k'), 990).size(), 989u + std::strlen("…"));
  EXPECT_EQ(printable_capped("θθθθ", 3), "θθ…");
}

TEST(SourceLocation, CutsALongFileAndPointer) {
  const SourceLocation where{std::string(5000, 'f'), 3, 7,
                             "/objects/0/" + std::string(3'000'000, 'k')};
  const std::string text = where.to_string();
  EXPECT_LT(text.size(), 2 * kMaxQuotedPathChars + 40);
  EXPECT_EQ(text.rfind(std::string(kMaxQuotedPathChars, 'f') + "…:3:7: /objects/0/k", 0), 0u);
  EXPECT_EQ(SourceLocation({"a\nb.json", 1, 2, "/x\x1b"}).to_string(), "a\\nb.json:1:2: /x\\x1b");
}

}  // namespace
}  // namespace ndr
