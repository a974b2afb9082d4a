// ParameterValue, from_yaml typing, range checks and ROS 2 parameters files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "rtgnav_core/parameter.hpp"
#include "rtgnav_core/parameter_file.hpp"

namespace rtgnav {
namespace {

::testing::AssertionResult has_substr(const std::string& text, const std::string& fragment) {
  if (text.find(fragment) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" lacks \"" << fragment << "\"";
}

::testing::AssertionResult starts_with(const std::string& text, const std::string& prefix) {
  if (text.compare(0, prefix.size(), prefix) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\"" << text << "\" does not start with \"" << prefix << "\"";
}

// Runs statement, expects ExceptionType, and returns its what() for message checks.
template <typename ExceptionType, typename Statement>
std::string message_of(Statement statement) {
  try {
    statement();
  } catch (const ExceptionType& error) {
    return error.what();
  } catch (const std::exception& other) {
    ADD_FAILURE() << "wrong exception type: " << other.what();
    return "";
  }
  ADD_FAILURE() << "no exception thrown";
  return "";
}

std::string type_error_of(const std::string& yaml_text) {
  return message_of<ParameterTypeError>([&] { ParameterValue::from_yaml(yaml_text); });
}

// --- ParameterValue -------------------------------------------------------------------------

TEST(ParameterValue, DefaultIsNotSet) {
  const ParameterValue value;
  EXPECT_EQ(value.type(), ParameterType::NotSet);
  EXPECT_EQ(value.to_string(), "not set");
}

TEST(ParameterValue, EachConstructorGivesItsType) {
  EXPECT_EQ(ParameterValue(true).type(), ParameterType::Bool);
  EXPECT_EQ(ParameterValue(3).type(), ParameterType::Integer);
  EXPECT_EQ(ParameterValue(int64_t{3}).type(), ParameterType::Integer);
  EXPECT_EQ(ParameterValue(2.5).type(), ParameterType::Double);
  EXPECT_EQ(ParameterValue("text").type(), ParameterType::String);
  EXPECT_EQ(ParameterValue(std::string("text")).type(), ParameterType::String);
  EXPECT_EQ(ParameterValue(std::vector<bool>{true}).type(), ParameterType::BoolArray);
  EXPECT_EQ(ParameterValue(std::vector<int64_t>{1}).type(), ParameterType::IntegerArray);
  EXPECT_EQ(ParameterValue(std::vector<double>{1.0}).type(), ParameterType::DoubleArray);
  EXPECT_EQ(ParameterValue(std::vector<std::string>{"a"}).type(), ParameterType::StringArray);
}

TEST(ParameterValue, GetReturnsTheHeldValue) {
  EXPECT_EQ(ParameterValue(false).get<bool>(), false);
  EXPECT_EQ(ParameterValue(-42).get<int64_t>(), -42);
  EXPECT_EQ(ParameterValue(int64_t{1} << 40).get<int64_t>(), int64_t{1} << 40);
  EXPECT_EQ(ParameterValue(0.25).get<double>(), 0.25);
  EXPECT_EQ(ParameterValue("rover").get<std::string>(), "rover");
  EXPECT_EQ(ParameterValue(std::vector<bool>({true, false})).get<std::vector<bool>>(),
            std::vector<bool>({true, false}));
  EXPECT_EQ(ParameterValue(std::vector<int64_t>({1, -2})).get<std::vector<int64_t>>(),
            std::vector<int64_t>({1, -2}));
  EXPECT_EQ(ParameterValue(std::vector<double>({0.5, 1.5})).get<std::vector<double>>(),
            std::vector<double>({0.5, 1.5}));
  EXPECT_EQ(ParameterValue(std::vector<std::string>({"a", "b"})).get<std::vector<std::string>>(),
            std::vector<std::string>({"a", "b"}));
}

TEST(ParameterValue, GetOfAnotherTypeThrowsNamingBothTypes) {
  // No silent conversion: an integer is not a double, as in rclcpp.
  EXPECT_EQ(message_of<ParameterTypeError>([] { ParameterValue(3).get<double>(); }),
            "wrong parameter type: expected [double] got [integer]");
  EXPECT_EQ(message_of<ParameterTypeError>([] { ParameterValue(3.0).get<int64_t>(); }),
            "wrong parameter type: expected [integer] got [double]");
  EXPECT_EQ(message_of<ParameterTypeError>([] { ParameterValue(true).get<std::string>(); }),
            "wrong parameter type: expected [string] got [bool]");
  EXPECT_EQ(message_of<ParameterTypeError>(
                [] { ParameterValue(std::vector<int64_t>{1}).get<std::vector<double>>(); }),
            "wrong parameter type: expected [double array] got [integer array]");
  EXPECT_EQ(message_of<ParameterTypeError>([] { ParameterValue().get<bool>(); }),
            "wrong parameter type: expected [bool] got [not set]");
  EXPECT_EQ(
      message_of<ParameterTypeError>([] { ParameterValue("a").get<std::vector<std::string>>(); }),
      "wrong parameter type: expected [string array] got [string]");
}

TEST(ParameterValue, TypeNames) {
  EXPECT_STREQ(to_string(ParameterType::NotSet), "not set");
  EXPECT_STREQ(to_string(ParameterType::Bool), "bool");
  EXPECT_STREQ(to_string(ParameterType::Integer), "integer");
  EXPECT_STREQ(to_string(ParameterType::Double), "double");
  EXPECT_STREQ(to_string(ParameterType::String), "string");
  EXPECT_STREQ(to_string(ParameterType::BoolArray), "bool array");
  EXPECT_STREQ(to_string(ParameterType::IntegerArray), "integer array");
  EXPECT_STREQ(to_string(ParameterType::DoubleArray), "double array");
  EXPECT_STREQ(to_string(ParameterType::StringArray), "string array");
}

TEST(ParameterValue, ToStringIsYamlLike) {
  EXPECT_EQ(ParameterValue(true).to_string(), "true");
  EXPECT_EQ(ParameterValue(false).to_string(), "false");
  EXPECT_EQ(ParameterValue(3).to_string(), "3");
  EXPECT_EQ(ParameterValue(-3).to_string(), "-3");
  EXPECT_EQ(ParameterValue(2.5).to_string(), "2.5");
  EXPECT_EQ(ParameterValue(2.0).to_string(), "2.0");  // still reads as a double
  EXPECT_EQ(ParameterValue(0.1).to_string(), "0.1");
  EXPECT_EQ(ParameterValue(1e20).to_string(), "1e+20");
  EXPECT_EQ(ParameterValue(std::numeric_limits<double>::infinity()).to_string(), ".inf");
  EXPECT_EQ(ParameterValue(-std::numeric_limits<double>::infinity()).to_string(), "-.inf");
  EXPECT_EQ(ParameterValue(std::nan("")).to_string(), ".nan");
  EXPECT_EQ(ParameterValue("text").to_string(), "\"text\"");
  EXPECT_EQ(ParameterValue("say \"hi\"\\\n").to_string(), "\"say \\\"hi\\\"\\\\\\n\"");
  EXPECT_EQ(ParameterValue(std::vector<bool>({true, false})).to_string(), "[true, false]");
  EXPECT_EQ(ParameterValue(std::vector<int64_t>({1, 2})).to_string(), "[1, 2]");
  EXPECT_EQ(ParameterValue(std::vector<double>({1.0, 0.5})).to_string(), "[1.0, 0.5]");
  EXPECT_EQ(ParameterValue(std::vector<std::string>({"a", "b c"})).to_string(), "[\"a\", \"b c\"]");
  EXPECT_EQ(ParameterValue(std::vector<int64_t>{}).to_string(), "[]");
}

TEST(ParameterValue, EqualityNeedsSameTypeAndValue) {
  EXPECT_EQ(ParameterValue(3), ParameterValue(int64_t{3}));
  EXPECT_NE(ParameterValue(3), ParameterValue(3.0));
  EXPECT_NE(ParameterValue(3), ParameterValue(4));
  EXPECT_NE(ParameterValue("3"), ParameterValue(3));
  EXPECT_EQ(ParameterValue(), ParameterValue());
  EXPECT_NE(ParameterValue(), ParameterValue(false));
  EXPECT_EQ(ParameterValue(std::vector<double>({1.0, 2.0})),
            ParameterValue(std::vector<double>({1.0, 2.0})));
  EXPECT_NE(ParameterValue(std::vector<double>({1.0, 2.0})),
            ParameterValue(std::vector<double>({1.0})));
  EXPECT_NE(ParameterValue(std::vector<int64_t>{}), ParameterValue(std::vector<double>{}));
}

TEST(ParameterValue, ToStringReadsBackThroughFromYaml) {
  const std::vector<ParameterValue> values = {
      ParameterValue(true),
      ParameterValue(-17),
      ParameterValue(2.0),
      ParameterValue(0.1),
      ParameterValue(1e-300),
      ParameterValue(-std::numeric_limits<double>::infinity()),
      ParameterValue("yes"),
      ParameterValue("12"),
      ParameterValue("tab\tquote\" back\\slash"),
      ParameterValue(std::vector<bool>({false, true})),
      ParameterValue(std::vector<int64_t>({3, -4})),
      ParameterValue(std::vector<double>({1.0, 2.5})),
      ParameterValue(std::vector<std::string>({"true", "1", "x y"})),
  };
  for (const ParameterValue& value : values) {
    EXPECT_EQ(ParameterValue::from_yaml(value.to_string()), value) << value.to_string();
  }
}

// --- from_yaml ------------------------------------------------------------------------------

TEST(FromYaml, BooleanWordsRclAccepts) {
  for (const char* word :
       {"true", "True", "TRUE", "yes", "Yes", "YES", "y", "Y", "on", "On", "ON"}) {
    EXPECT_EQ(ParameterValue::from_yaml(word), ParameterValue(true)) << word;
  }
  for (const char* word :
       {"false", "False", "FALSE", "no", "No", "NO", "n", "N", "off", "Off", "OFF"}) {
    EXPECT_EQ(ParameterValue::from_yaml(word), ParameterValue(false)) << word;
  }
  // Not in rcl's list: text.
  EXPECT_EQ(ParameterValue::from_yaml("tRUE"), ParameterValue("tRUE"));
  EXPECT_EQ(ParameterValue::from_yaml("yES"), ParameterValue("yES"));
}

TEST(FromYaml, Integers) {
  EXPECT_EQ(ParameterValue::from_yaml("3"), ParameterValue(3));
  EXPECT_EQ(ParameterValue::from_yaml("-7"), ParameterValue(-7));
  EXPECT_EQ(ParameterValue::from_yaml("+5"), ParameterValue(5));
  EXPECT_EQ(ParameterValue::from_yaml("0"), ParameterValue(0));
  EXPECT_EQ(ParameterValue::from_yaml("0x1F"), ParameterValue(31));  // strtoll base 0, as rcl
  EXPECT_EQ(ParameterValue::from_yaml("010"), ParameterValue(8));    // octal, as rcl
  EXPECT_EQ(ParameterValue::from_yaml("9223372036854775807"),
            ParameterValue(std::numeric_limits<int64_t>::max()));
  EXPECT_EQ(ParameterValue::from_yaml("-9223372036854775808"),
            ParameterValue(std::numeric_limits<int64_t>::min()));
}

TEST(FromYaml, IntegerTooLargeBecomesDoubleAsInRcl) {
  EXPECT_EQ(ParameterValue::from_yaml("9223372036854775808"),
            ParameterValue(9223372036854775808.0));
}

TEST(FromYaml, Doubles) {
  EXPECT_EQ(ParameterValue::from_yaml("2.5"), ParameterValue(2.5));
  EXPECT_EQ(ParameterValue::from_yaml("-2.0"), ParameterValue(-2.0));
  EXPECT_EQ(ParameterValue::from_yaml("1e3"), ParameterValue(1000.0));
  EXPECT_EQ(ParameterValue::from_yaml("1.5E-2"), ParameterValue(0.015));
  EXPECT_EQ(ParameterValue::from_yaml(".5"), ParameterValue(0.5));
  EXPECT_EQ(ParameterValue::from_yaml("5."), ParameterValue(5.0));
  const double infinity = std::numeric_limits<double>::infinity();
  for (const char* text : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}) {
    EXPECT_EQ(ParameterValue::from_yaml(text), ParameterValue(infinity)) << text;
  }
  for (const char* text : {"-.inf", "-.Inf", "-.INF"}) {
    EXPECT_EQ(ParameterValue::from_yaml(text), ParameterValue(-infinity)) << text;
  }
  for (const char* text : {".nan", ".NaN", ".NAN"}) {
    const ParameterValue value = ParameterValue::from_yaml(text);
    ASSERT_EQ(value.type(), ParameterType::Double) << text;
    EXPECT_TRUE(std::isnan(value.get<double>())) << text;
  }
}

TEST(FromYaml, DoubleOutOfRangeStaysTextAsInRcl) {
  EXPECT_EQ(ParameterValue::from_yaml("1e999"), ParameterValue("1e999"));
}

TEST(FromYaml, OtherTextIsAString) {
  EXPECT_EQ(ParameterValue::from_yaml("hello"), ParameterValue("hello"));
  EXPECT_EQ(ParameterValue::from_yaml("hello world"), ParameterValue("hello world"));
  EXPECT_EQ(ParameterValue::from_yaml("1.2.3"), ParameterValue("1.2.3"));
  EXPECT_EQ(ParameterValue::from_yaml("12abc"), ParameterValue("12abc"));
  EXPECT_EQ(ParameterValue::from_yaml("/map"), ParameterValue("/map"));
  EXPECT_EQ(ParameterValue::from_yaml("  padded  "), ParameterValue("padded"));  // YAML trims
}

TEST(FromYaml, QuotedScalarsStayStrings) {
  EXPECT_EQ(ParameterValue::from_yaml("'3'"), ParameterValue("3"));
  EXPECT_EQ(ParameterValue::from_yaml("\"2.5\""), ParameterValue("2.5"));
  EXPECT_EQ(ParameterValue::from_yaml("\"true\""), ParameterValue("true"));
  EXPECT_EQ(ParameterValue::from_yaml("'on'"), ParameterValue("on"));
  EXPECT_EQ(ParameterValue::from_yaml("\"\""), ParameterValue(""));
  EXPECT_EQ(ParameterValue::from_yaml("''"), ParameterValue(""));
  EXPECT_EQ(ParameterValue::from_yaml("!!str 42"), ParameterValue("42"));
  EXPECT_EQ(ParameterValue::from_yaml("\"a\\tb\""), ParameterValue("a\tb"));
}

TEST(FromYaml, ArraysOfEveryType) {
  EXPECT_EQ(ParameterValue::from_yaml("[true, no, On]"),
            ParameterValue(std::vector<bool>({true, false, true})));
  EXPECT_EQ(ParameterValue::from_yaml("[1, -2, 0x10]"),
            ParameterValue(std::vector<int64_t>({1, -2, 16})));
  EXPECT_EQ(ParameterValue::from_yaml("[1.5, -2.0, 1e3]"),
            ParameterValue(std::vector<double>({1.5, -2.0, 1000.0})));
  EXPECT_EQ(ParameterValue::from_yaml("[a, 'b c', \"3\", \"true\"]"),
            ParameterValue(std::vector<std::string>({"a", "b c", "3", "true"})));
  EXPECT_EQ(ParameterValue::from_yaml("[7]"), ParameterValue(std::vector<int64_t>({7})));
  EXPECT_EQ(ParameterValue::from_yaml("- 1\n- 2\n"), ParameterValue(std::vector<int64_t>({1, 2})));
}

TEST(FromYaml, IntegersMixedIntoDoublesMakeADoubleArray) {
  EXPECT_EQ(ParameterValue::from_yaml("[1, 2.5]"), ParameterValue(std::vector<double>({1.0, 2.5})));
  EXPECT_EQ(ParameterValue::from_yaml("[2.5, 1, -3]"),
            ParameterValue(std::vector<double>({2.5, 1.0, -3.0})));
}

TEST(FromYaml, MixedTypesThrowNamingTheElement) {
  const std::string bool_after_integer = type_error_of("[1, true]");
  EXPECT_TRUE(has_substr(bool_after_integer, "mixed-type sequence"));
  EXPECT_TRUE(has_substr(bool_after_integer, "element 1 (true) is of type bool"));
  EXPECT_TRUE(has_substr(bool_after_integer, "element 0 is of type integer"));
  // A quoted number is a string, so this mixes strings and integers.
  EXPECT_TRUE(has_substr(type_error_of("[1, '2']"), "element 1 (\"2\") is of type string"));
  EXPECT_TRUE(has_substr(type_error_of("[a, 1.5]"), "element 1 (1.5) is of type double"));
}

TEST(FromYaml, EmptySequenceThrows) {
  EXPECT_TRUE(has_substr(type_error_of("[]"), "empty sequence"));
}

TEST(FromYaml, NoValueThrows) {
  EXPECT_TRUE(has_substr(type_error_of(""), "has no value"));
  EXPECT_TRUE(has_substr(type_error_of("~"), "has no value"));
  EXPECT_TRUE(has_substr(type_error_of("null"), "has no value"));
}

TEST(FromYaml, MapsAndNestedSequencesThrow) {
  EXPECT_TRUE(has_substr(type_error_of("{a: 1}"), "is a map"));
  EXPECT_TRUE(has_substr(type_error_of("[[1, 2], [3]]"), "sequence element 0 is a sequence"));
  EXPECT_TRUE(has_substr(type_error_of("[1, {a: 1}]"), "sequence element 1 is a map"));
}

TEST(FromYaml, SyntaxErrorThrows) {
  const std::string message = type_error_of("[1, 2");
  EXPECT_TRUE(has_substr(message, "invalid YAML parameter value '[1, 2'"));
  EXPECT_TRUE(has_substr(message, "end of sequence flow not found"));
}

// --- ranges ---------------------------------------------------------------------------------

ParameterDescriptor integer_range(int64_t from, int64_t to, uint64_t step) {
  ParameterDescriptor descriptor;
  descriptor.integer_range = IntegerRange{from, to, step};
  return descriptor;
}

ParameterDescriptor floating_point_range(double from, double to, double step) {
  ParameterDescriptor descriptor;
  descriptor.floating_point_range = FloatingPointRange{from, to, step};
  return descriptor;
}

TEST(ParameterRange, IntegerWithoutStep) {
  const ParameterDescriptor range = integer_range(0, 10, 0);
  for (const int value : {0, 1, 5, 10}) {
    EXPECT_EQ(check_parameter_range("rate", ParameterValue(value), range), "") << value;
  }
  EXPECT_EQ(check_parameter_range("rate", ParameterValue(-1), range),
            "Parameter {rate} doesn't comply with integer range: -1 is not in [0, 10]");
  EXPECT_EQ(check_parameter_range("rate", ParameterValue(11), range),
            "Parameter {rate} doesn't comply with integer range: 11 is not in [0, 10]");
}

TEST(ParameterRange, IntegerWithStep) {
  const ParameterDescriptor range = integer_range(0, 10, 3);
  for (const int value : {0, 3, 6, 9}) {
    EXPECT_EQ(check_parameter_range("count", ParameterValue(value), range), "") << value;
  }
  // The bounds always pass, on the step grid or not, as rclcpp checks them first.
  EXPECT_EQ(check_parameter_range("count", ParameterValue(10), range), "");
  EXPECT_EQ(check_parameter_range("count", ParameterValue(4), range),
            "Parameter {count} doesn't comply with integer range: 4 is not 0 + k * 3 in [0, 10]");
  EXPECT_TRUE(has_substr(check_parameter_range("count", ParameterValue(12), range),
                         "12 is not in [0, 10]"));
}

TEST(ParameterRange, IntegerStepCountsFromANegativeStart) {
  const ParameterDescriptor range = integer_range(-5, 5, 5);
  for (const int value : {-5, 0, 5}) {
    EXPECT_EQ(check_parameter_range("offset", ParameterValue(value), range), "") << value;
  }
  EXPECT_TRUE(
      has_substr(check_parameter_range("offset", ParameterValue(1), range), "1 is not -5 + k * 5"));
  EXPECT_TRUE(has_substr(check_parameter_range("offset", ParameterValue(-4), range),
                         "-4 is not -5 + k * 5"));
}

TEST(ParameterRange, IntegerStepOverTheWholeInt64Range) {
  // value - from exceeds int64 here: the check must not overflow.
  const int64_t min = std::numeric_limits<int64_t>::min();
  const int64_t max = std::numeric_limits<int64_t>::max();
  const ParameterDescriptor range = integer_range(min, max, 2);
  EXPECT_EQ(check_parameter_range("big", ParameterValue(int64_t{0}), range), "");
  EXPECT_EQ(check_parameter_range("big", ParameterValue(max - 1), range), "");
  EXPECT_EQ(check_parameter_range("big", ParameterValue(max), range), "");  // a bound
  EXPECT_TRUE(
      has_substr(check_parameter_range("big", ParameterValue(int64_t{1}), range), "1 is not"));
}

TEST(ParameterRange, DoubleWithoutStep) {
  const ParameterDescriptor range = floating_point_range(0.0, 1.0, 0.0);
  for (const double value : {0.0, 0.25, 1.0}) {
    EXPECT_EQ(check_parameter_range("gain", ParameterValue(value), range), "") << value;
  }
  // rclcpp's bound tolerance: 100 ulp of |value + bound|.
  EXPECT_EQ(check_parameter_range("gain", ParameterValue(1.0 + 1e-14), range), "");
  EXPECT_EQ(check_parameter_range("gain", ParameterValue(1.0 + 1e-12), range),
            "Parameter {gain} doesn't comply with floating point range: 1.000000000001 is not "
            "in [0.0, 1.0]");
  EXPECT_TRUE(has_substr(check_parameter_range("gain", ParameterValue(-0.1), range),
                         "-0.1 is not in [0.0, 1.0]"));
}

TEST(ParameterRange, DoubleWithStep) {
  const ParameterDescriptor range = floating_point_range(0.0, 1.0, 0.1);
  for (const double value : {0.0, 0.1, 0.3, 0.1 * 3, 0.7, 0.9, 1.0}) {
    EXPECT_EQ(check_parameter_range("ratio", ParameterValue(value), range), "") << value;
  }
  EXPECT_EQ(check_parameter_range("ratio", ParameterValue(0.35), range),
            "Parameter {ratio} doesn't comply with floating point range: 0.35 is not 0.0 + k * "
            "0.1 in [0.0, 1.0]");
  EXPECT_TRUE(has_substr(check_parameter_range("ratio", ParameterValue(0.3 + 1e-9), range),
                         "is not 0.0 + k * 0.1"));
}

TEST(ParameterRange, DoubleStepAcceptsZeroInsideASymmetricRange) {
  // -0.3 + 3 * 0.1 is 5.6e-17, not 0: rclcpp's purely relative tolerance would reject 0.0.
  const ParameterDescriptor range = floating_point_range(-0.3, 0.3, 0.1);
  for (const double value : {-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3}) {
    EXPECT_EQ(check_parameter_range("steer", ParameterValue(value), range), "") << value;
  }
  EXPECT_TRUE(has_substr(check_parameter_range("steer", ParameterValue(0.05), range),
                         "0.05 is not -0.3 + k * 0.1"));
}

TEST(ParameterRange, NanAndInfinitiesFailAFloatingPointRange) {
  const double infinity = std::numeric_limits<double>::infinity();
  for (const ParameterDescriptor& range :
       {floating_point_range(0.0, 1.0, 0.0), floating_point_range(0.0, 1.0, 0.5)}) {
    EXPECT_TRUE(has_substr(check_parameter_range("x", ParameterValue(std::nan("")), range),
                           ".nan is not in [0.0, 1.0]"));
    EXPECT_TRUE(has_substr(check_parameter_range("x", ParameterValue(infinity), range),
                           ".inf is not in [0.0, 1.0]"));
    EXPECT_TRUE(has_substr(check_parameter_range("x", ParameterValue(-infinity), range),
                           "-.inf is not in [0.0, 1.0]"));
  }
}

TEST(ParameterRange, ArraysAreCheckedElementByElement) {
  const ParameterDescriptor integers = integer_range(0, 10, 5);
  EXPECT_EQ(
      check_parameter_range("ids", ParameterValue(std::vector<int64_t>({0, 5, 10})), integers), "");
  EXPECT_EQ(
      check_parameter_range("ids", ParameterValue(std::vector<int64_t>({0, 5, 11})), integers),
      "Parameter {ids} doesn't comply with integer range: element 2: 11 is not in [0, 10]");
  EXPECT_TRUE(
      has_substr(check_parameter_range("ids", ParameterValue(std::vector<int64_t>({3})), integers),
                 "element 0: 3 is not 0 + k * 5"));
  EXPECT_EQ(check_parameter_range("ids", ParameterValue(std::vector<int64_t>{}), integers), "");

  const ParameterDescriptor doubles = floating_point_range(-1.0, 1.0, 0.5);
  EXPECT_EQ(
      check_parameter_range("w", ParameterValue(std::vector<double>({-1.0, 0.0, 0.5})), doubles),
      "");
  EXPECT_TRUE(has_substr(
      check_parameter_range("w", ParameterValue(std::vector<double>({0.5, 0.75})), doubles),
      "Parameter {w} doesn't comply with floating point range: element 1: "
      "0.75 is not -1.0 + k * 0.5"));
}

TEST(ParameterRange, ARangeOfTheOtherKindFails) {
  EXPECT_EQ(check_parameter_range("v", ParameterValue(0.5), integer_range(0, 1, 0)),
            "Parameter {v} doesn't comply with integer range: it does not apply to type double");
  EXPECT_EQ(check_parameter_range("n", ParameterValue(1), floating_point_range(0.0, 2.0, 0.0)),
            "Parameter {n} doesn't comply with floating point range: it does not apply to type "
            "integer");
  EXPECT_TRUE(has_substr(check_parameter_range("b", ParameterValue(true), integer_range(0, 1, 0)),
                         "does not apply to type bool"));
}

TEST(ParameterRange, NoRangeOrNoValuePasses) {
  EXPECT_EQ(check_parameter_range("s", ParameterValue("anything"), ParameterDescriptor{}), "");
  EXPECT_EQ(check_parameter_range("x", ParameterValue(1e300), ParameterDescriptor{}), "");
  EXPECT_EQ(check_parameter_range("u", ParameterValue(), integer_range(0, 1, 0)), "");
}

// --- parameters files -----------------------------------------------------------------------

class ParameterFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "rtgnav_params_XXXXXX");
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    directory_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  std::string write_file(const std::string& name, const std::string& text) const {
    const std::string path = (directory_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  std::string load_error(const std::string& path) const {
    return message_of<ParameterFileError>([&] { load_parameter_file(path); });
  }

  std::filesystem::path directory_;
};

TEST_F(ParameterFile, PlainFileWithEveryScalarType) {
  const std::string path = write_file("plain.yaml",
                                      "# rover controller\n"
                                      "controller:\n"
                                      "  ros__parameters:\n"
                                      "    enabled: true\n"
                                      "    rate_hz: 10\n"
                                      "    gain: 0.5\n"
                                      "    frame_id: base_link\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].node_pattern, "/controller");  // '/' prepended
  EXPECT_EQ(entries[0].name, "enabled");
  EXPECT_EQ(entries[0].value, ParameterValue(true));
  EXPECT_EQ(entries[0].line, 4);
  EXPECT_EQ(entries[1].name, "rate_hz");
  EXPECT_EQ(entries[1].value, ParameterValue(10));
  EXPECT_EQ(entries[1].line, 5);
  EXPECT_EQ(entries[2].name, "gain");
  EXPECT_EQ(entries[2].value, ParameterValue(0.5));
  EXPECT_EQ(entries[3].name, "frame_id");
  EXPECT_EQ(entries[3].value, ParameterValue("base_link"));
  EXPECT_EQ(entries[3].line, 7);
}

TEST_F(ParameterFile, FullyQualifiedNodeNameIsKept) {
  const std::string path =
      write_file("fq.yaml", "/rover/planner:\n  ros__parameters:\n    horizon_s: 4.0\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].node_pattern, "/rover/planner");
  EXPECT_EQ(entries[0].value, ParameterValue(4.0));
}

TEST_F(ParameterFile, NestedNamespacesJoinWithSlashes) {
  const std::string path = write_file("nested.yaml",
                                      "rover:\n"
                                      "  planner:\n"
                                      "    ros__parameters:\n"
                                      "      horizon_s: 4.0\n"
                                      "  nmpc:\n"
                                      "    ros__parameters:\n"
                                      "      steps: 20\n"
                                      "/outer:\n"
                                      "  inner/:\n"  // a trailing '/' is not doubled, as rcl
                                      "    node:\n"
                                      "      ros__parameters:\n"
                                      "        x: 1\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].node_pattern, "/rover/planner");
  EXPECT_EQ(entries[0].name, "horizon_s");
  EXPECT_EQ(entries[1].node_pattern, "/rover/nmpc");
  EXPECT_EQ(entries[1].name, "steps");
  EXPECT_EQ(entries[1].line, 7);
  EXPECT_EQ(entries[2].node_pattern, "/outer/inner/node");
}

TEST_F(ParameterFile, NestedParameterMapsFlattenWithDots) {
  const std::string path = write_file("flat.yaml",
                                      "planner:\n"
                                      "  ros__parameters:\n"
                                      "    limits:\n"
                                      "      v_max_m_s: 1.0\n"
                                      "      turn: {omega_max_rad_s: 0.5, enabled: yes}\n"
                                      "    power.limit_w: 200\n"
                                      "    empty_group: {}\n"
                                      "    top: 1\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(entries[0].name, "limits.v_max_m_s");
  EXPECT_EQ(entries[0].value, ParameterValue(1.0));
  EXPECT_EQ(entries[1].name, "limits.turn.omega_max_rad_s");
  EXPECT_EQ(entries[1].value, ParameterValue(0.5));
  EXPECT_EQ(entries[1].line, 5);
  EXPECT_EQ(entries[2].name, "limits.turn.enabled");
  EXPECT_EQ(entries[2].value, ParameterValue(true));
  EXPECT_EQ(entries[3].name, "power.limit_w");
  EXPECT_EQ(entries[3].value, ParameterValue(200));
  EXPECT_EQ(entries[4].name, "top");
}

TEST_F(ParameterFile, QuotedScalarsStayStrings) {
  const std::string path = write_file("quoted.yaml",
                                      "node:\n"
                                      "  ros__parameters:\n"
                                      "    single: '3'\n"
                                      "    double_quoted: \"true\"\n"
                                      "    tagged: !!str 1.5\n"
                                      "    empty: \"\"\n"
                                      "    block: |\n"
                                      "      42\n"
                                      "    plain: 42\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 6u);
  EXPECT_EQ(entries[0].value, ParameterValue("3"));
  EXPECT_EQ(entries[1].value, ParameterValue("true"));
  EXPECT_EQ(entries[2].value, ParameterValue("1.5"));
  EXPECT_EQ(entries[3].value, ParameterValue(""));
  EXPECT_EQ(entries[4].value, ParameterValue("42\n"));
  EXPECT_EQ(entries[5].value, ParameterValue(42));
}

TEST_F(ParameterFile, ArraysOfEveryType) {
  const std::string path = write_file("arrays.yaml",
                                      "node:\n"
                                      "  ros__parameters:\n"
                                      "    flags: [true, false, on]\n"
                                      "    ids: [1, 2, 3]\n"
                                      "    weights: [0.5, 1.5]\n"
                                      "    mixed_numbers: [1, 2.5]\n"
                                      "    names: [a, 'b c', \"7\"]\n"
                                      "    block:\n"
                                      "      - 4\n"
                                      "      - 5\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 6u);
  EXPECT_EQ(entries[0].value, ParameterValue(std::vector<bool>({true, false, true})));
  EXPECT_EQ(entries[1].value, ParameterValue(std::vector<int64_t>({1, 2, 3})));
  EXPECT_EQ(entries[2].value, ParameterValue(std::vector<double>({0.5, 1.5})));
  EXPECT_EQ(entries[3].value, ParameterValue(std::vector<double>({1.0, 2.5})));
  EXPECT_EQ(entries[4].value, ParameterValue(std::vector<std::string>({"a", "b c", "7"})));
  EXPECT_EQ(entries[5].name, "block");
  EXPECT_EQ(entries[5].value, ParameterValue(std::vector<int64_t>({4, 5})));
  EXPECT_EQ(entries[5].line, 9);
}

TEST_F(ParameterFile, SeveralDocumentsAreReadInTurn) {
  const std::string path = write_file("documents.yaml",
                                      "a:\n  ros__parameters: {x: 1}\n"
                                      "---\n"
                                      "b:\n  ros__parameters: {y: 2}\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].node_pattern, "/a");
  EXPECT_EQ(entries[1].node_pattern, "/b");
  EXPECT_EQ(entries[1].line, 5);
}

TEST_F(ParameterFile, EmptyFileHasNoEntriesAsInRcl) {
  EXPECT_TRUE(load_parameter_file(write_file("empty.yaml", "")).empty());
  EXPECT_TRUE(load_parameter_file(write_file("comments.yaml", "# nothing yet\n\n")).empty());
  EXPECT_TRUE(load_parameter_file(write_file("braces.yaml", "{}\n")).empty());
}

TEST_F(ParameterFile, WildcardsSelectNodes) {
  const std::string path = write_file("wildcards.yaml",
                                      "/**:\n"
                                      "  ros__parameters:\n"
                                      "    use_sim_time: true\n"
                                      "/**/planner:\n"
                                      "  ros__parameters:\n"
                                      "    horizon_s: 4.0\n"
                                      "/rover/*:\n"
                                      "  ros__parameters:\n"
                                      "    in_rover: true\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].node_pattern, "/**");
  EXPECT_EQ(entries[1].node_pattern, "/**/planner");
  EXPECT_EQ(entries[2].node_pattern, "/rover/*");

  using Parameters = std::map<std::string, ParameterValue>;
  EXPECT_EQ(parameters_for_node(entries, "/planner"),
            (Parameters{{"use_sim_time", true}, {"horizon_s", 4.0}}));
  EXPECT_EQ(parameters_for_node(entries, "/rover/planner"),
            (Parameters{{"use_sim_time", true}, {"horizon_s", 4.0}, {"in_rover", true}}));
  EXPECT_EQ(parameters_for_node(entries, "/rover/nmpc"),
            (Parameters{{"use_sim_time", true}, {"in_rover", true}}));
  EXPECT_EQ(parameters_for_node(entries, "/rover/arm/planner"),
            (Parameters{{"use_sim_time", true}, {"horizon_s", 4.0}}));
  EXPECT_EQ(parameters_for_node(entries, "/sim"), (Parameters{{"use_sim_time", true}}));
}

TEST_F(ParameterFile, WildcardNamespaceAboveANodeName) {
  // `/**: {node: {...}}` is the nested way of writing "/**/node".
  const std::string path =
      write_file("nested_wildcard.yaml", "/**:\n  sim:\n    ros__parameters:\n      rtf: 0\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].node_pattern, "/**/sim");
  EXPECT_EQ(parameters_for_node(entries, "/a/b/sim").at("rtf"), ParameterValue(0));
  EXPECT_TRUE(parameters_for_node(entries, "/a/b/simulator").empty());
}

TEST_F(ParameterFile, LaterEntriesOverrideEarlierOnes) {
  const std::string path = write_file("order.yaml",
                                      "/**:\n"
                                      "  ros__parameters: {rate_hz: 1, frame: odom}\n"
                                      "controller:\n"
                                      "  ros__parameters: {rate_hz: 50}\n"
                                      "/**/other:\n"
                                      "  ros__parameters: {rate_hz: 7}\n");
  const std::vector<ParameterFileEntry> entries = load_parameter_file(path);
  const auto controller = parameters_for_node(entries, "/controller");
  EXPECT_EQ(controller.at("rate_hz"), ParameterValue(50));
  EXPECT_EQ(controller.at("frame"), ParameterValue("odom"));
  EXPECT_EQ(parameters_for_node(entries, "/other").at("rate_hz"), ParameterValue(7));
  EXPECT_EQ(parameters_for_node(entries, "/third").at("rate_hz"), ParameterValue(1));

  // The specific entry first, the wildcard after: the wildcard wins, by order alone.
  const std::string reversed = write_file("reversed.yaml",
                                          "controller:\n"
                                          "  ros__parameters: {rate_hz: 50}\n"
                                          "/**:\n"
                                          "  ros__parameters: {rate_hz: 1}\n");
  EXPECT_EQ(parameters_for_node(load_parameter_file(reversed), "/controller").at("rate_hz"),
            ParameterValue(1));
}

TEST_F(ParameterFile, LaterFilesOverrideEarlierOnes) {
  const std::string defaults =
      write_file("defaults.yaml", "/**:\n  ros__parameters: {rate_hz: 10, gain: 0.5}\n");
  const std::string mission =
      write_file("mission.yaml", "controller:\n  ros__parameters: {rate_hz: 20}\n");
  std::vector<ParameterFileEntry> entries = load_parameter_file(defaults);
  const std::vector<ParameterFileEntry> later = load_parameter_file(mission);
  entries.insert(entries.end(), later.begin(), later.end());
  const auto controller = parameters_for_node(entries, "/controller");
  EXPECT_EQ(controller.size(), 2u);
  EXPECT_EQ(controller.at("rate_hz"), ParameterValue(20));
  EXPECT_EQ(controller.at("gain"), ParameterValue(0.5));
}

TEST(NodePattern, MatchesAsRclcppWildcards) {
  EXPECT_TRUE(node_pattern_matches("/controller", "/controller"));
  EXPECT_TRUE(node_pattern_matches("controller", "/controller"));
  EXPECT_FALSE(node_pattern_matches("/controller", "/ns/controller"));
  EXPECT_FALSE(node_pattern_matches("/controller", "/controller2"));

  EXPECT_TRUE(node_pattern_matches("/**", "/controller"));
  EXPECT_TRUE(node_pattern_matches("/**", "/a/b/c"));
  EXPECT_TRUE(node_pattern_matches("**", "/a/b"));

  EXPECT_TRUE(node_pattern_matches("/**/node", "/node"));  // zero namespaces
  EXPECT_TRUE(node_pattern_matches("/**/node", "/a/b/node"));
  EXPECT_FALSE(node_pattern_matches("/**/node", "/a/node/x"));
  EXPECT_TRUE(node_pattern_matches("/ns/**", "/ns/a/b"));
  EXPECT_TRUE(node_pattern_matches("/ns/**", "/ns"));
  EXPECT_TRUE(node_pattern_matches("/ns/**/node", "/ns/node"));
  EXPECT_FALSE(node_pattern_matches("/ns/**/node", "/other/node"));

  EXPECT_TRUE(node_pattern_matches("/ns/*", "/ns/a"));
  EXPECT_FALSE(node_pattern_matches("/ns/*", "/ns/a/b"));  // exactly one token
  EXPECT_FALSE(node_pattern_matches("/ns/*", "/ns"));
  EXPECT_FALSE(node_pattern_matches("/ns/*", "/other/a"));
  EXPECT_TRUE(node_pattern_matches("/*", "/controller"));
  EXPECT_FALSE(node_pattern_matches("/*", "/ns/controller"));
  EXPECT_TRUE(node_pattern_matches("/*/node", "/ns/node"));
  EXPECT_FALSE(node_pattern_matches("/*/node", "/node"));

  EXPECT_TRUE(node_pattern_matches("/cam*", "/camera_front"));  // inside a token
  EXPECT_TRUE(node_pattern_matches("/cam*", "/cam"));
  EXPECT_TRUE(node_pattern_matches("/*_front", "/camera_front"));
  EXPECT_FALSE(node_pattern_matches("/cam*", "/lidar"));
  EXPECT_FALSE(node_pattern_matches("/cam*", "/ns/camera"));
}

// --- malformed files ------------------------------------------------------------------------

TEST_F(ParameterFile, UnreadableFileNamesThePath) {
  const std::string missing = (directory_ / "missing.yaml").string();
  const std::string message = load_error(missing);
  EXPECT_TRUE(starts_with(message, missing + ":0: cannot open the parameters file"));
  EXPECT_TRUE(has_substr(message, "No such file or directory"));
  EXPECT_TRUE(starts_with(load_error(directory_.string()),
                          directory_.string() + ":0: cannot read the parameters file"));
}

TEST_F(ParameterFile, SyntaxErrorGivesFileAndLine) {
  const std::string path = write_file("syntax.yaml",
                                      "controller:\n"
                                      "  ros__parameters:\n"
                                      "    rate_hz: 10\n"
                                      "    name: a: b\n");
  const std::string message = load_error(path);
  EXPECT_TRUE(starts_with(message, path + ":4: YAML syntax error: "));
  EXPECT_TRUE(has_substr(message, "illegal map value"));

  const std::string indentation = write_file("indentation.yaml",
                                             "controller:\n"
                                             "  ros__parameters:\n"
                                             "    rate_hz: 10\n"
                                             "   gain: 1\n");
  EXPECT_TRUE(starts_with(load_error(indentation), indentation + ":4: YAML syntax error: "));
}

TEST_F(ParameterFile, MissingRosParametersNamesFileLineAndKey) {
  const std::string path = write_file("missing_params.yaml",
                                      "planner:\n"
                                      "  ros__parameters:\n"
                                      "    horizon_s: 4.0\n"
                                      "controller:\n"
                                      "  rate_hz: 10\n");
  const std::string message = load_error(path);
  EXPECT_TRUE(starts_with(message, path + ":5: 'rate_hz' is outside any ros__parameters"));
  EXPECT_TRUE(has_substr(message, "node entry 'controller'"));
}

TEST_F(ParameterFile, NodeEntryWithNothingUnderIt) {
  const std::string null_entry = write_file("null_entry.yaml",
                                            "a:\n  ros__parameters: {x: 1}\n"
                                            "controller:\n");
  EXPECT_TRUE(starts_with(load_error(null_entry),
                          null_entry + ":3: node entry 'controller' has no ros__parameters"));
  const std::string empty_entry = write_file("empty_entry.yaml", "controller: {}\n");
  EXPECT_TRUE(starts_with(load_error(empty_entry),
                          empty_entry + ":1: node entry 'controller' has no ros__parameters"));
  const std::string value_entry = write_file("value_entry.yaml", "rate_hz: 10\n");
  const std::string message = load_error(value_entry);
  EXPECT_TRUE(
      starts_with(message, value_entry + ":1: node entry 'rate_hz' has no ros__parameters"));
  EXPECT_TRUE(has_substr(message, "the value '10'"));
}

TEST_F(ParameterFile, TopLevelMustBeAMap) {
  const std::string path = write_file("list.yaml", "- controller\n- planner\n");
  EXPECT_TRUE(starts_with(load_error(path), path + ":1: the top level must be a map"));
  const std::string scalar = write_file("scalar.yaml", "\n\njust text\n");
  EXPECT_TRUE(starts_with(load_error(scalar), scalar + ":3: the top level must be a map"));
}

TEST_F(ParameterFile, RosParametersNeedsANodeAndAMap) {
  const std::string top = write_file("top.yaml", "ros__parameters:\n  x: 1\n");
  EXPECT_TRUE(starts_with(load_error(top), top + ":1: ros__parameters at the top level"));
  const std::string not_map = write_file("not_map.yaml", "node:\n  ros__parameters: [1, 2]\n");
  EXPECT_TRUE(starts_with(load_error(not_map),
                          not_map + ":2: ros__parameters of node '/node' must be a map"));
  const std::string null_params = write_file("null_params.yaml", "node:\n  ros__parameters:\n");
  EXPECT_TRUE(starts_with(load_error(null_params),
                          null_params + ":2: ros__parameters of node '/node' must be a map"));
}

TEST_F(ParameterFile, InvalidNodeNameIsNamed) {
  const std::string path = write_file("bad_name.yaml",
                                      "good:\n  ros__parameters: {x: 1}\n"
                                      "\"my node\":\n  ros__parameters: {x: 1}\n");
  const std::string message = load_error(path);
  EXPECT_TRUE(starts_with(message, path + ":3: invalid node name '/my node'"));
  const std::string digit = write_file("digit.yaml", "/ns/2nd:\n  ros__parameters: {x: 1}\n");
  EXPECT_TRUE(starts_with(load_error(digit), digit + ":1: invalid node name '/ns/2nd'"));
  const std::string doubled = write_file("doubled.yaml", "/ns//node:\n  ros__parameters: {x: 1}\n");
  EXPECT_TRUE(starts_with(load_error(doubled), doubled + ":1: invalid node name '/ns//node'"));
}

TEST_F(ParameterFile, BadValuesNameTheKey) {
  const std::string mixed = write_file("mixed.yaml",
                                       "controller:\n"
                                       "  ros__parameters:\n"
                                       "    pid:\n"
                                       "      gains: [1, true]\n");
  const std::string mixed_message = load_error(mixed);
  EXPECT_TRUE(starts_with(
      mixed_message, mixed + ":4: parameter 'pid.gains' of '/controller': mixed-type sequence"));
  EXPECT_TRUE(has_substr(mixed_message, "element 1 (true) is of type bool"));

  const std::string maps = write_file("maps.yaml",
                                      "planner:\n"
                                      "  ros__parameters:\n"
                                      "    waypoints:\n"
                                      "      - {x: 1, y: 2}\n");
  EXPECT_TRUE(starts_with(load_error(maps), maps + ":4: parameter 'waypoints' of '/planner': "
                                                   "sequence element 0 is a map"));

  const std::string nested = write_file("nested_seq.yaml",
                                        "n:\n  ros__parameters:\n"
                                        "    grid: [[1, 2], [3, 4]]\n");
  EXPECT_TRUE(
      starts_with(load_error(nested),
                  nested + ":3: parameter 'grid' of '/n': sequence element 0 is a sequence"));

  const std::string empty = write_file("empty_seq.yaml",
                                       "n:\n  ros__parameters:\n"
                                       "    obstacles: []\n");
  EXPECT_TRUE(starts_with(load_error(empty),
                          empty + ":3: parameter 'obstacles' of '/n': an empty sequence"));

  const std::string no_value = write_file("no_value.yaml",
                                          "n:\n  ros__parameters:\n"
                                          "    frame_id:\n"
                                          "    other: 1\n");
  EXPECT_TRUE(starts_with(load_error(no_value),
                          no_value + ":3: parameter 'frame_id' of '/n' has no value"));
}

}  // namespace
}  // namespace rtgnav
