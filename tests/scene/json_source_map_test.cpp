#include "scene/json_source_map.h"

#include <gtest/gtest.h>

namespace ndr {
namespace {

TEST(JsonSourceMap, FindsValuesAndKeysThroughCommentsAndEscapes) {
  const std::string text =
      "// a comment with \"quotes\" and { braces\n"             // line 1
      "{\n"                                                     // 2
      "  \"dim\": 4, /* block\n"                                // 3
      "   comment */ \"a\\\"b/c~\": [10, {\"θ\": \"x,]\"}],\n"  // 4
      "  \"\\u00e9\": null\n"                                   // 5
      "}\n";
  const JsonSourceMap map = JsonSourceMap::scan(text);
  EXPECT_EQ(map.find("/dim").value.line, 3);
  EXPECT_EQ(map.find("/dim").value.column, 10);
  EXPECT_EQ(map.find("/dim").key.column, 3);
  // Key a"b/c~ is escaped in the pointer as a"b~1c~0.
  const auto array = map.find("/a\"b~1c~0");
  EXPECT_EQ(array.key.line, 4);
  EXPECT_EQ(array.key.column, 15);
  EXPECT_EQ(array.value.column, 26);
  EXPECT_EQ(map.find("/a\"b~1c~0/0").value.column, 27);
  // "θ" counts as one column.
  EXPECT_EQ(map.find("/a\"b~1c~0/1/θ").key.column, 32);
  EXPECT_EQ(map.find("/a\"b~1c~0/1/θ").value.column, 37);
  EXPECT_EQ(map.find("/é").value.line, 5);  // \u00e9 decoded, as nlohmann decodes keys
  // A pointer with no entry falls back to the nearest enclosing value.
  EXPECT_EQ(map.find("/dim/nothing").value.column, 10);
  EXPECT_EQ(map.find("").value.line, 2);
  EXPECT_TRUE(map.duplicate_keys().empty());
}

TEST(JsonSourceMap, SkipsAByteOrderMark) {
  const JsonSourceMap map = JsonSourceMap::scan("\xEF\xBB\xBF{\"a\": 1}");
  EXPECT_EQ(map.find("/a").key.column, 2);
  EXPECT_EQ(map.find("/a").value.column, 7);
}

TEST(JsonSourceMap, ReportsDuplicateKeys) {
  const JsonSourceMap map = JsonSourceMap::scan("{\"a\": {\"b\": 1,\n \"b\": 2}}");
  ASSERT_EQ(map.duplicate_keys().size(), 1u);
  EXPECT_EQ(map.duplicate_keys()[0].pointer, "/a/b");
  EXPECT_EQ(map.duplicate_keys()[0].first.column, 8);
  EXPECT_EQ(map.duplicate_keys()[0].again.line, 2);
  EXPECT_EQ(map.duplicate_keys()[0].again.column, 2);
}

TEST(JsonSourceMap, NamesValuesByTheirKey) {
  EXPECT_EQ(JsonSourceMap::value_name("/dim"), "\"dim\"");
  EXPECT_EQ(JsonSourceMap::value_name("/objects/0/keys/1/rotations/0/2"), "\"rotations\"[0][2]");
  EXPECT_EQ(JsonSourceMap::value_name("/a~1b"), "\"a/b\"");
  EXPECT_EQ(JsonSourceMap::value_name(""), "the scene");
}

}  // namespace
}  // namespace ndr
