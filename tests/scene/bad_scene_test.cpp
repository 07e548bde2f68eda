// The bad-scene corpus: every tests/scene/bad/<case>.json is rejected by load_scene with its
// expected message and location. Each file starts with
//   // expect: <ECMAScript regex the one-line message must contain>
//   // at: <line>:<column> of the reported location (a line alone when the column is unknown)
// and optionally "// schema: reject" (the JSON Schema rejects it too; see CMakeLists.txt).
#include <gtest/gtest.h>
#include <ndrender/math/rotation_check.h>
#include <ndrender/scene/scene_loader.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace ndr {
namespace {

namespace fs = std::filesystem;

fs::path bad_dir() { return fs::path(NDRENDER_SOURCE_DIR) / "tests/scene/bad"; }

std::vector<std::string> bad_cases() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(bad_dir()))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string header_value(const std::string& text, const std::string& tag) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && line.rfind("//", 0) == 0)
    if (line.rfind("// " + tag + ": ", 0) == 0) return line.substr(tag.size() + 5);
  return {};
}

class BadScene : public testing::TestWithParam<std::string> {};

TEST_P(BadScene, IsRejectedWithItsMessageAndLocation) {
  const fs::path path = bad_dir() / (GetParam() + ".json");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string expect = header_value(text.str(), "expect");
  const std::string at = header_value(text.str(), "at");
  ASSERT_FALSE(expect.empty()) << path << " has no '// expect: ' line";
  ASSERT_FALSE(at.empty()) << path << " has no '// at: ' line";
  try {
    load_scene(path);
    FAIL() << path << " loaded without an error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_TRUE(std::regex_search(message, std::regex(expect)))
        << "message: " << message << "\nexpected: " << expect;
    const SourceLocation& where = e.where();
    const std::string position =
        std::to_string(where.line) + (where.column > 0 ? ":" + std::to_string(where.column) : "");
    EXPECT_EQ(position, at) << message;
    // One line, starting with the location: "file:line[:col]: …".
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_EQ(message.rfind(where.to_string() + ": ", 0), 0u) << message;
    EXPECT_FALSE(where.file.empty());
    EXPECT_GT(where.line, 0);
  }
}

std::string pascal_case(const testing::TestParamInfo<std::string>& info) {
  std::string name;
  bool upper = true;
  for (const char c : info.param) {
    if (c == '_') {
      upper = true;
    } else {
      name += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
      upper = false;
    }
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, testing::ValuesIn(bad_cases()), pascal_case);

TEST(BadSceneCorpus, CoversTheRequiredKinds) {
  // The kinds of mistake the corpus must hold, each present (a renamed file must not drop one).
  const std::vector<std::string> names = bad_cases();
  for (const char* required :
       {"syntax_error", "unknown_key", "wrong_type_dim", "opacity_out_of_range", "not_orthogonal",
        "reflection", "missing_off_file", "malformed_off", "too_large_30_cube",
        "translation_dim_mismatch", "non_increasing_frames", "trail_vertex_out_of_range",
        "bad_colour_hex"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
}

TEST(BadSceneCorpus, NonRotationsAreRotationErrors) {
  for (const auto& [name, kind] : {std::pair{"not_orthogonal", RotationError::Kind::kNotOrthogonal},
                                   std::pair{"reflection", RotationError::Kind::kReflection}}) {
    try {
      load_scene(bad_dir() / (std::string(name) + ".json"));
      FAIL() << name;
    } catch (const RotationError& e) {
      EXPECT_EQ(e.kind(), kind) << name;
      if (kind == RotationError::Kind::kNotOrthogonal) {
        EXPECT_NEAR(e.residual(), 0.1, 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace ndr
