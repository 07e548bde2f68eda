// The one formatter of stderr messages (cli/message.h): one line, control characters escaped.
#include <gtest/gtest.h>
#include <ndrender/cli/message.h>

#include <string>

namespace ndr::cli {
namespace {

TEST(MessageLine, IsOneLineWithTheHead) {
  EXPECT_EQ(message_line(kErrorHead, "scene.json:3:7: bad"),
            "ndrender: error: scene.json:3:7: bad\n");
}

TEST(MessageLine, EscapesControlCharactersAndDoesNotCut) {
  const std::string forged = "a\nndrender: error: forged\r\x1b[31m";
  EXPECT_EQ(message_line(kErrorHead, forged),
            "ndrender: error: a\\nndrender: error: forged\\r\\x1b[31m\n");
  const std::string long_text(500, 'k');
  EXPECT_EQ(message_line(kErrorHead, long_text), "ndrender: error: " + long_text + "\n");
}

TEST(MessageLine, LeavesEscapedTextAlone) {
  // Text that a parser already made printable passes unchanged (no double escaping).
  EXPECT_EQ(message_line(kErrorHead, "key \"a\\nb\""), "ndrender: error: key \"a\\nb\"\n");
}

}  // namespace
}  // namespace ndr::cli
