#include "core/error.h"

#include <gtest/gtest.h>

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
