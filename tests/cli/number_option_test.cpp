// The one rule for numeric options (cli/number_option.h): the whole text is one finite number in
// the option's range; everything else is an InputError naming the option, the text and the range.
#include <gtest/gtest.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/core/error.h>

#include <string>
#include <vector>

namespace ndr::cli {
namespace {

std::string integer_error(const std::string& text, IntegerRange range = {1, 16384}) {
  try {
    parse_integer_option("--width", text, range);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string real_error(const std::string& text, RealRange range = {}) {
  try {
    parse_real_option("--at", text, range);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(IntegerOption, ReadsDecimalIntegersInTheRange) {
  EXPECT_EQ(parse_integer_option("--width", "1", {1, 16384}), 1);
  EXPECT_EQ(parse_integer_option("--width", "16384", {1, 16384}), 16384);
  EXPECT_EQ(parse_integer_option("--width", "+640", {1, 16384}), 640);
  EXPECT_EQ(parse_integer_option("--threads", "0", kNonNegativeIntegers), 0);
}

TEST(IntegerOption, StatesTheRangeReadably) {
  EXPECT_EQ(integer_error("0"), "--width is 0; expected an integer from 1 to 16384");
  EXPECT_EQ(integer_error("16385"), "--width is 16385; expected an integer from 1 to 16384");
  EXPECT_EQ(integer_error("-1", kNonNegativeIntegers), "--width is -1; expected an integer ≥ 0");
  EXPECT_EQ(integer_error("1.5"), "--width is 1.5; expected an integer from 1 to 16384");
}

TEST(IntegerOption, RefusesTextThatIsNotOneInteger) {
  EXPECT_EQ(integer_error(""), "--width is empty; expected an integer from 1 to 16384");
  EXPECT_EQ(integer_error("abc"), "--width is \"abc\"; expected an integer from 1 to 16384");
  for (const char* text : {"nan", "inf", "12px", " 12", "12 ", "0x10", "1e3", "99999999999"}) {
    EXPECT_NE(integer_error(text).find("expected an integer from 1 to 16384"), std::string::npos)
        << text;
  }
}

TEST(RealOption, ReadsFiniteNumbers) {
  EXPECT_EQ(parse_real_option("--at", "-2.5", {}), -2.5);
  EXPECT_EQ(parse_real_option("--at", "+1e-3", {}), 1e-3);
  EXPECT_EQ(parse_real_option("--at", "1e300", {}), 1e300);
  EXPECT_EQ(parse_real_option("--step", "1", {0.0, 1.0, true}), 1.0);
}

TEST(RealOption, RefusesNaNInfinityEmptyAndGarbage) {
  EXPECT_EQ(real_error("nan"), "--at is nan; expected a finite number");
  EXPECT_EQ(real_error("-inf"), "--at is -inf; expected a finite number");
  EXPECT_EQ(real_error(""), "--at is empty; expected a finite number");
  EXPECT_EQ(real_error("0.5x"), "--at is \"0.5x\"; expected a finite number");
  EXPECT_EQ(real_error("1e999"), "--at is \"1e999\"; expected a finite number");  // overflows
  for (const char* text : {"NaN", "INF", "infinity", "nan(1)", " 1", "1 ", "0x1p3", ",5", "--1"}) {
    EXPECT_NE(real_error(text), "(accepted)") << text;
  }
}

TEST(RealOption, StatesEachKindOfRange) {
  EXPECT_EQ(real_error("0", {0.0, 1.0, true}), "--at is 0; expected a finite number in (0, 1]");
  EXPECT_EQ(real_error("101", {0.0, 100.0}), "--at is 101; expected a finite number in [0, 100]");
  EXPECT_EQ(real_error("-0.5", {0.0}), "--at is -0.5; expected a finite number ≥ 0");
  EXPECT_EQ(real_error("inf", {0.0}), "--at is inf; expected a finite number ≥ 0");
  EXPECT_EQ(real_error("0", {0.0, RealRange{}.max, true}),
            "--at is 0; expected a finite number > 0");
}

TEST(NumberOption, EchoedTextCannotStartASecondLine) {
  const std::string message = real_error("1\nndrender: error: forged");
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find("\\n"), std::string::npos) << message;
}

// Through CLI11: the option's text reaches the rule unchanged, and an option not given keeps the
// default.
TEST(NumberOption, ParsesThroughCli11) {
  CLI::App app;
  int width = 0;
  double at = 7;
  add_integer_option(app, "--width", width, "w", {1, 16384});
  add_real_option(app, "--at", at, "x", {});
  app.parse(std::vector<std::string>{"640", "--width"});  // CLI11 takes them in reverse order
  EXPECT_EQ(width, 640);
  EXPECT_EQ(at, 7);
  EXPECT_THROW(app.parse(std::vector<std::string>{"", "--at"}), InputError);
}

TEST(NumberOption, ChoicesListTheValues) {
  CLI::App app;
  int bits = 8;
  add_integer_choice_option(app, "--bits", bits, "b", {8, 16});
  try {
    app.parse(std::vector<std::string>{"12", "--bits"});
    FAIL() << "accepted --bits 12";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--bits is 12; expected 8 or 16");
  }
  app.parse(std::vector<std::string>{"16", "--bits"});
  EXPECT_EQ(bits, 16);
}

}  // namespace
}  // namespace ndr::cli
