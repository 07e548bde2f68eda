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

TEST(MessageLine, StaysUnderAThousandCharactersWhateverTheText) {
  // A 3 MB unknown key, or a text of escapes (each control byte becomes four characters).
  for (const std::string& text : {std::string(3'000'000, 'k'), std::string(5000, '\x1b'),
                                  std::string(2000, '\n') + "x", std::string(4000, '\xff')}) {
    const std::string line = message_line(kErrorHead, text);
    std::size_t chars = 0;
    for (std::size_t i = 0; i < line.size(); ++i)
      chars += (static_cast<unsigned char>(line[i]) & 0xC0) != 0x80;
    EXPECT_LE(chars, kMaxMessageChars + 1);  // and the newline
    EXPECT_LT(chars, 1000u);
    EXPECT_EQ(line.find('\n'), line.size() - 1);
    EXPECT_EQ(line.substr(line.size() - 4), "…\n");
  }
}

TEST(Shown, EscapesANameForStdoutButDoesNotCutIt) {
  const std::string name = std::string(2000, 'd') + "/a\nb\x07\u202E.png";
  EXPECT_EQ(shown(name), std::string(2000, 'd') + "/a\\nb\\x07\\u202E.png");
}

}  // namespace
}  // namespace ndr::cli
