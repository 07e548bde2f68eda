#include <gtest/gtest.h>
#include <ndrender/core/json_reader.h>
#include <ndrender/core/json_size.h>

#include <chrono>

namespace ndr {
namespace {

// The InputError that parsing (and reading every member of) `text` throws.
InputError json_error_of(const std::string& text) {
  try {
    JsonDocument::parse(text, "t.json", "the test");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "no error for " << text.substr(0, 80);
  return InputError("none");
}

std::string position(const InputError& e) {
  return std::to_string(e.where().line) + ":" + std::to_string(e.where().column);
}

std::string nested(int depth, const std::string& inner = "") {
  return std::string(static_cast<std::size_t>(depth), '[') + inner +
         std::string(static_cast<std::size_t>(depth), ']');
}

TEST(JsonReader, LocatesValuesAndKeysThroughCommentsAndEscapes) {
  const std::string text =
      "// a comment with \"quotes\" and { braces\n"             // line 1
      "{\n"                                                     // 2
      "  \"dim\": 4, /* block\n"                                // 3
      "   comment */ \"a\\\"b/c~\": [10, {\"θ\": \"x,]\"}],\n"  // 4
      "  \"\\u00e9\": null\n"                                   // 5
      "}\n";
  const JsonDocument d = JsonDocument::parse(text, "t.json", "the test");
  const JsonValue dim = *d.root().member("dim");
  EXPECT_EQ(dim.where().to_string(), "t.json:3:10: /dim");
  EXPECT_EQ(dim.key_where().column, 3);
  EXPECT_EQ(*dim.whole(), 4);
  const JsonValue array = *d.root().member("a\"b/c~");
  EXPECT_EQ(array.pointer(), "/a\"b~1c~0");  // RFC 6901 escaping
  EXPECT_EQ(array.key_where().column, 15);
  EXPECT_EQ(array.where().column, 26);
  EXPECT_EQ(array[0].where().column, 27);
  const JsonValue theta = *array[1].member("θ");  // "θ" is one column
  EXPECT_EQ(theta.key_where().column, 32);
  EXPECT_EQ(theta.where().column, 37);
  EXPECT_EQ(theta.string(), "x,]");
  EXPECT_EQ(d.root().member("é")->where().line, 5);  // \u00e9 decoded
  EXPECT_EQ(d.locate("/a\"b~1c~0/1/θ").column, 37);
  EXPECT_EQ(d.locate("/dim/nothing").to_string(), "t.json:3:10: /dim");  // nearest enclosing
  EXPECT_EQ(d.root().where().line, 2);
}

TEST(JsonReader, SkipsAByteOrderMark) {
  const JsonDocument d = JsonDocument::parse("\xEF\xBB\xBF{\"a\": 1}", "t.json", "the test");
  EXPECT_EQ(d.root().member("a")->key_where().column, 2);
  EXPECT_EQ(d.root().member("a")->where().column, 7);
}

TEST(JsonReader, NamesValuesByTheirKey) {
  const JsonDocument d =
      JsonDocument::parse("{\"keys\": [{\"r\": [[0, 1, 2]]}]}", "t.json", "the test");
  const JsonValue r = *d.root().member("keys")->operator[](0).member("r");
  EXPECT_EQ(r[0][2].name(), "\"r\"[0][2]");
  EXPECT_EQ(d.root().name(), "the test");
  EXPECT_EQ(r[0].description(), "an array of 3");
  EXPECT_EQ(JsonDocument::value_name("/objects/0/keys/1/rotations/0/2"), "\"rotations\"[0][2]");
  EXPECT_EQ(JsonDocument::value_name("/a~1b"), "\"a/b\"");
}

TEST(JsonReader, TypedAccessSaysWhatWasExpected) {
  const JsonDocument d =
      JsonDocument::parse("{\"n\": \"x\\ny\", \"f\": 2.5, \"w\": 60.0}", "t.json", "the test");
  try {
    d.root().member("n")->as_number("a count");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "\"n\" is the string \"x\\ny\"; expected a count");  // echoed escaped
    EXPECT_EQ(position(e), "1:7");
  }
  EXPECT_THROW(d.root().member("f")->as_integer(), InputError);
  EXPECT_EQ(d.root().member("w")->as_integer(), 60);  // JSON does not tell 60 from 60.0
}

// Depth: 64 nested arrays and objects parse, 65 are an error at the 65th bracket.
TEST(JsonReader, CapsNestingDepthAt64) {
  EXPECT_NO_THROW(JsonDocument::parse(nested(kMaxJsonDepth), "t.json", "the test"));
  const InputError e = json_error_of(nested(kMaxJsonDepth + 1));
  EXPECT_EQ(position(e), "1:65");
  EXPECT_NE(e.message().find("nest deeper than 64 levels"), std::string::npos) << e.what();
  // Objects count as levels as arrays do.
  std::string objects;
  for (int i = 0; i < kMaxJsonDepth; ++i) objects += "{\"a\":";
  EXPECT_EQ(position(json_error_of(objects + "[]")), "1:" + std::to_string(5 * kMaxJsonDepth + 1));
}

// 30 000 nested arrays crashed the old recursive reader; 40 siblings 10 000 deep took GBs.
TEST(JsonReader, DeepInputsFailFastWithoutExhaustingTheStack) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(position(json_error_of("{\"k\": " + nested(30000) + "}")), "1:70");
  std::string siblings = "[";
  for (int i = 0; i < 40; ++i) siblings += (i ? "," : "") + nested(10000);
  siblings += "]";
  EXPECT_EQ(position(json_error_of(siblings)), "1:65");
  // Generous: both are one pass over under 1 MB.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

// A NUL after a `//` comment made the old source map loop forever.
TEST(JsonReader, EndsOnNulBytesAnywhere) {
  std::string reproducer = "//";  // printf '//\0005\000\n{"a":[}'
  reproducer += '\0';
  reproducer += '5';
  reproducer += '\0';
  reproducer += "\n{\"a\":[}";
  const InputError e = json_error_of(reproducer);
  EXPECT_EQ(position(e), "2:7");
  EXPECT_NE(e.message().find("found '}'"), std::string::npos) << e.what();
  EXPECT_EQ(position(json_error_of(std::string("{\"a\": 1\0}", 9))), "1:8");  // NUL between tokens
  EXPECT_EQ(position(json_error_of(std::string("[1, 2]\0", 7))), "1:7");      // NUL after the value
  EXPECT_EQ(position(json_error_of(std::string("\"a\0b\"", 5))), "1:3");      // raw NUL in a string
}

TEST(JsonReader, RefusesNulInStrings) {
  const InputError e = json_error_of("{\"name\":\n  \"out\\u0000x\"}");
  EXPECT_EQ(position(e), "2:3");
  EXPECT_NE(e.message().find("NUL"), std::string::npos) << e.what();
  EXPECT_EQ(position(json_error_of("{\"a\\u0000\": 1}")), "1:2");  // in a key too
}

TEST(JsonReader, NumbersBeyondADoubleAreErrorsAtTheirPlace) {
  const InputError e = json_error_of("{\"dim\": 1e309}");
  EXPECT_EQ(position(e), "1:9");
  EXPECT_NE(e.message().find("the number 1e309 is too large for a double"), std::string::npos);
  EXPECT_EQ(position(json_error_of("[0,\n -2e308]")), "2:2");
  EXPECT_EQ(position(json_error_of("[1" + std::string(400, '0') + "]")), "1:2");  // no exponent
  EXPECT_EQ(position(json_error_of("[0.5e99999999999999999999]")), "1:2");  // exponent overflows
  // Underflow is not an error: below the smallest subnormal a magnitude rounds to 0.
  const JsonDocument d = JsonDocument::parse(
      "[1e-400, 5e-324, -0.0000000000000001e-320, 1.7976931348623157e308, 1e-99999999999999999999]",
      "t.json", "the test");
  EXPECT_EQ(d.root()[0].number(), 0);
  EXPECT_GT(d.root()[1].number(), 0);
  EXPECT_EQ(d.root()[2].number(), 0);
  EXPECT_EQ(d.root()[3].number(), 1.7976931348623157e308);
  EXPECT_EQ(d.root()[4].number(), 0);
}

TEST(JsonReader, DuplicateKeysAreErrorsAtTheSecondKey) {
  const InputError top = json_error_of("{\"a\": 1,\n \"a\": 2}");
  EXPECT_EQ(position(top), "2:2");
  EXPECT_EQ(top.message(),
            "\"a\" is given twice (first at line 1, column 2); expected each key once");
  const InputError inner = json_error_of("[{\"x\": {\"b\": 1, \"c\": 2, \"b\": 3}}]");
  EXPECT_EQ(position(inner), "1:25");
  EXPECT_EQ(inner.where().json_path, "/0/x/b");
  // The same key in two objects is no duplicate; "\u0062" is "b".
  EXPECT_NO_THROW(JsonDocument::parse("[{\"b\": 1}, {\"b\": 2}]", "t.json", "the test"));
  EXPECT_EQ(position(json_error_of("{\"b\": 1, \"\\u0062\": 2}")), "1:10");
}

TEST(JsonReader, SyntaxErrorsSayWhatWasExpected) {
  const InputError comma = json_error_of("{\"a\": [1, 2,\n]}");
  EXPECT_EQ(position(comma), "2:1");
  EXPECT_NE(comma.message().find("a trailing comma before ']' is not allowed"), std::string::npos);
  EXPECT_EQ(json_error_of("{\"a\": 1 \"b\": 2}").message(),
            "syntax error: found a string; expected ',' or '}' after an object member");
  EXPECT_EQ(json_error_of("").message(), "the file is empty; expected a JSON value");
  EXPECT_EQ(position(json_error_of("[1, NaN]")), "1:5");
  EXPECT_EQ(position(json_error_of("/* open")), "1:1");
  EXPECT_EQ(position(json_error_of("[01]")), "1:3");
  EXPECT_EQ(position(json_error_of("\"\xff\"")), "1:2");     // not UTF-8
  EXPECT_EQ(position(json_error_of("\"\\ud800\"")), "1:2");  // a lone surrogate
  EXPECT_EQ(position(json_error_of("[1] [2]")), "1:5");
}

TEST(JsonReader, WalksAnObjectsMembersInTheOrderOfTheText) {
  // A map whose keys are data ({"<index>": colour}): read by position, with each key and place.
  const JsonDocument d =
      JsonDocument::parse("{\"map\": {\"7\": 1, \"a/b\": [2]}}", "t.json", "the test");
  const JsonValue map = *d.root().member("map");
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map[0].key(), "7");
  EXPECT_EQ(map[0].key_where().column, 10);  // its opening quote
  EXPECT_EQ(*map[0].whole(), 1);
  EXPECT_EQ(map[1].key(), "a/b");
  EXPECT_EQ(map[1].pointer(), "/map/a~1b");
  EXPECT_EQ(map[1][0].key(), "");  // an array element has no key
  EXPECT_EQ(d.root().key(), "");
  // Reading members by position asks for no key: the map's keys are not "unknown" keys.
  d.report_unused();
}

TEST(JsonReader, ReportsTheFirstKeyNobodyAskedFor) {
  const JsonDocument d = JsonDocument::parse("{\"style\": {\"edge_color\": 1, \"edge_colour\": 2}}",
                                             "t.json", "the scene");
  const JsonValue style = *d.root().member("style");
  style.as_object("style", "a style");
  style.member("edge_color");
  style.member("opacity");  // asked for but absent: still a known key
  try {
    d.report_unused();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(),
              "unknown key \"edge_colour\" in the style (did you mean \"edge_color\"?); expected "
              "one of edge_color, opacity");
    EXPECT_EQ(position(e), "1:29");
  }
  EXPECT_EQ(d.keys_asked().at("style"), (std::vector<std::string>{"edge_color", "opacity"}));
}

TEST(JsonReader, LongUnknownKeysGetNoSuggestionAndAreCut) {
  const std::string key = std::string(70, 'o') + "pacity";
  const JsonDocument d =
      JsonDocument::parse("{\"" + key + "\": 1, \"x\\u001b\": 2}", "t.json", "the scene");
  d.root().as_object("scene", "a scene");
  d.root().member(std::string(70, 'o') + "pacit");  // one edit away: would be suggested
  try {
    d.report_unused();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message().find("did you mean"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find(std::string(80, 'o').substr(0, 70) + "pacity\""), std::string::npos);
    EXPECT_NE(e.message().find("at the top level"), std::string::npos);
  }
  d.root().member(key);
  try {
    d.report_unused();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("unknown key \"x\\x1b\""), std::string::npos) << e.what();
  }
}

TEST(JsonReader, ReadsOnlyRegularFiles) {
  for (const char* path : {"/dev/zero", "/"}) {
    try {
      JsonDocument::read_file(path, "scene file", "the scene");
      FAIL() << path;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_TRUE(m.find("not a regular file") != std::string::npos ||
                  m.find("is a folder") != std::string::npos)
          << m;
    }
  }
}

}  // namespace
}  // namespace ndr

namespace ndr {
namespace {

TEST(JsonSize, CountsEveryValueButNotKeysCommentsOrStringContents) {
  // 1 object, 1 array, 1, 2, "x,[" (a value), null, {} : 7 values, 1 string value.
  const JsonSize size = json_size(
      "// [1, 2] \"not\" counted\n{\"a\": [1, 2.5e3, \"x,[\"], /* {} */ \"b\" : null, \"c\": {}}");
  EXPECT_EQ(size.values, 7u);
  EXPECT_EQ(size.strings, 1u);
  EXPECT_EQ(json_size("").values, 0u);
  EXPECT_EQ(json_size("\"unterminated").values, 1u);
}

TEST(JsonSize, TheTreeIsABoundedMultipleOfTheText) {
  // The densest text for the tree: one-digit numbers in short arrays, 2 bytes a value. The tree
  // is at most kJsonNodeBytes a value plus the copy of the text, so 25 bytes a byte of text (and
  // the outer array's few bytes).
  std::string text = "[";
  for (int i = 0; i < 100'000; ++i) text += std::string(i ? "," : "") + "[0,1,0,1]";
  text += "]";
  const JsonDocument d = JsonDocument::parse(text, "t.json", "the test");
  EXPECT_LE(d.memory_bytes(), 25.0 * static_cast<double>(text.size()) + 1024);
  EXPECT_GE(d.memory_bytes(), static_cast<double>(text.size()));  // it holds the text
}

TEST(JsonSize, ATreeOverTheLimitIsRefusedBeforeItIsBuilt) {
  JsonSize size;
  size.values = 40'000'000;  // 40 M values of 48 bytes: 1.8 GiB
  const std::string problem = json_tree_problem(size);
  EXPECT_NE(problem.find("the limit is about 1.5 GiB"), std::string::npos) << problem;
  size.values = 1'000'000;
  EXPECT_EQ(json_tree_problem(size), "");
}

}  // namespace
}  // namespace ndr
