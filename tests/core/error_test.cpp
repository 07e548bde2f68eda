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
