#include <gtest/gtest.h>
#include <ndrender/core/error.h>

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

}  // namespace
}  // namespace ndr
