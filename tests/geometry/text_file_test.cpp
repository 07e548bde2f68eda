#include "geometry/text_file.h"

#include <gtest/gtest.h>

namespace ndr {
namespace {

TEST(TextPosition, CountsLinesAndCodePoints) {
  const std::string text = "ab\n\xCE\xB8=1\n";  // "θ" is two bytes, one column
  EXPECT_EQ(text_position(text, 0).line, 1);
  EXPECT_EQ(text_position(text, 1).column, 2);
  EXPECT_EQ(text_position(text, 3).line, 2);
  EXPECT_EQ(text_position(text, 3).column, 1);
  EXPECT_EQ(text_position(text, 5).column, 2);  // '=' after θ
}

TEST(ReadTextFile, MissingFileNamesThePlaceThatAskedForIt) {
  try {
    read_text_file("no/such/file.off", "OFF file",
                   SourceLocation{"scene.json", 3, 9, "/objects/0/shape/file"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scene.json:3:9: /objects/0/shape/file: cannot find the OFF file 'no/such/file.off'; "
              "expected an existing file "
              "(relative paths are taken from the scene file's folder)");
  }
}

}  // namespace
}  // namespace ndr
