// .msg definitions read at run time and the generic CDR <-> YAML codec: parsing rules,
// hand-worked XCDR1 bytes, ros2-style YAML text, and every kind of bad input.
// (tests/interfaces checks the codec byte for byte against every generated type.)
#include <gtest/gtest.h>

#include "rtgnav_core/message_yaml.hpp"

using namespace rtgnav;

namespace {

MessageDefinitions definitions_with(const std::vector<std::pair<std::string, std::string>>& messages) {
  MessageDefinitions definitions({"/nonexistent"});
  for (const auto& [type, text] : messages) definitions.add(MessageDefinitions::parse(type, text, type + ".msg"));
  return definitions;
}

std::string expect_error(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

}  // namespace

TEST(MessageDefinition, ParsesFieldsArraysBoundsDefaultsAndSkipsConstants) {
  const auto definition = MessageDefinitions::parse("demo/Sample", R"(# a comment line
int32 COUNT=3            # a constant: not a field
string NAME = 'x#y'      # nor this
float64 x 0.5            # a default value
string<=8 label "a # b"
uint8[4] fixed
int16[<=3] bounded
Point[] points           # same package
std_msgs/Header header
)", "Sample.msg");
  EXPECT_EQ(definition.type_name, "demo/msg/Sample");
  ASSERT_EQ(definition.fields.size(), 6u);
  EXPECT_EQ(definition.fields[0].name, "x");
  EXPECT_EQ(definition.fields[0].type, FieldType::Float64);
  EXPECT_EQ(definition.fields[0].default_value, "0.5");
  EXPECT_EQ(definition.fields[1].type, FieldType::String);
  EXPECT_EQ(definition.fields[1].string_bound, 8u);
  EXPECT_EQ(definition.fields[1].default_value, "\"a # b\"");
  EXPECT_EQ(definition.fields[2].array, FieldDefinition::Array::Fixed);
  EXPECT_EQ(definition.fields[2].array_size, 4u);
  EXPECT_EQ(definition.fields[3].array, FieldDefinition::Array::Bounded);
  EXPECT_EQ(definition.fields[3].array_size, 3u);
  EXPECT_EQ(definition.fields[4].message_type, "demo/msg/Point");
  EXPECT_EQ(definition.fields[4].array, FieldDefinition::Array::Unbounded);
  EXPECT_EQ(definition.fields[5].message_type, "std_msgs/msg/Header");
}

TEST(MessageDefinition, EmptyMessageGetsRosidlsPlaceholderAndErrorsNameTheLine) {
  const auto empty = MessageDefinitions::parse("std_msgs/msg/Empty", "# nothing\n");
  ASSERT_EQ(empty.fields.size(), 1u);
  EXPECT_EQ(empty.fields[0].name, "structure_needs_at_least_one_member");
  EXPECT_NE(expect_error([] { MessageDefinitions::parse("a/B", "int32 x\nfloat64[abc] y\n", "B.msg"); }).find("B.msg:2"),
            std::string::npos);
  EXPECT_NE(expect_error([] { MessageDefinitions::parse("a/B", "int32\n", "B.msg"); }).find("B.msg:1"), std::string::npos);
  EXPECT_NE(expect_error([] { MessageDefinitions::parse("a/B", "float64<=3 x\n", "B.msg"); }).find("only strings"),
            std::string::npos);
  EXPECT_NE(expect_error([] { normalize_message_type("nopackage"); }).find("nopackage"), std::string::npos);
  MessageDefinitions nowhere({"/nonexistent"});
  EXPECT_NE(expect_error([&] { nowhere.get("std_msgs/msg/String"); }).find("share/std_msgs/msg/String.msg"),
            std::string::npos);
}

TEST(MessageYaml, EncodesHandWorkedXcdr1Bytes) {
  // uint8 a; float64 b (aligned to 8 after the header); string c; int16[] d
  auto definitions = definitions_with({{"demo/msg/Mixed", "uint8 a\nfloat64 b\nstring c\nint16[] d\n"}});
  const auto bytes = encode_message(definitions, "demo/msg/Mixed", YAML::Load("{a: 7, b: 1.5, c: hi, d: [-2, 3]}"));
  const std::vector<uint8_t> expected = {
      0x00, 0x01, 0x00, 0x00,                          // CDR little endian
      0x07, 0, 0, 0, 0, 0, 0, 0,                       // a, then padding to 8
      0, 0, 0, 0, 0, 0, 0xF8, 0x3F,                    // b = 1.5
      0x03, 0, 0, 0, 'h', 'i', 0,                      // c: length with the NUL
      0,                                               // padding to 4
      0x02, 0, 0, 0, 0xFE, 0xFF, 0x03, 0x00};          // d: count, -2, 3
  EXPECT_EQ(bytes, expected);
  const YAML::Node decoded = decode_message(definitions, "demo/msg/Mixed", bytes);
  EXPECT_EQ(decoded["a"].Scalar(), "7");
  EXPECT_EQ(decoded["b"].Scalar(), "1.5");
  EXPECT_EQ(decoded["c"].Scalar(), "hi");
  EXPECT_EQ(decoded["d"][0].Scalar(), "-2");
}

TEST(MessageYaml, TextIsLaidOutAsRos2EchoPrintsIt) {
  auto definitions = definitions_with({
      {"demo/msg/Point", "float64 x\nfloat32 y\n"},
      {"demo/msg/Shape", "string name\nstring id\nPoint[] points\nfloat64[2] range\nbool closed\nPoint[] none\n"}});
  const auto bytes = encode_message(definitions, "demo/msg/Shape",
                                    YAML::Load("{name: '', id: '12', points: [{x: 1, y: 0.1}, {x: -2.5e-7}], "
                                               "range: [.nan, .inf], closed: true}"));
  EXPECT_EQ(yaml_text(decode_message(definitions, "demo/msg/Shape", bytes)),
            "name: ''\n"
            "id: '12'\n"
            "points:\n"
            "- x: 1.0\n"
            "  y: 0.1\n"
            "- x: -2.5e-07\n"
            "  y: 0.0\n"
            "range:\n"
            "- .nan\n"
            "- .inf\n"
            "closed: true\n"
            "none: []\n");
}

TEST(MessageYaml, TextParsesBackToTheSameBytes) {
  auto definitions = definitions_with({{"demo/msg/Note", "string text\nint64 when\nfloat64 value\nuint8[] raw\n"}});
  const auto bytes = encode_message(definitions, "demo/msg/Note",
                                    YAML::Load("{text: \"it's: 'quoted' # here\", when: -9000000000, value: 0.1, raw: [0, 255]}"));
  const std::string text = yaml_text(decode_message(definitions, "demo/msg/Note", bytes));
  EXPECT_EQ(encode_message(definitions, "demo/msg/Note", YAML::Load(text)), bytes) << text;
}

TEST(MessageYaml, DefaultsFillMissingFieldsAndTruncationMarksLongSequences) {
  auto definitions = definitions_with({{"demo/msg/Defaults", "float64 gain 2.5\nstring name 'rover'\nint32[] values [4, 5, 6]\n"}});
  const auto bytes = encode_message(definitions, "demo/msg/Defaults", YAML::Load("{}"));
  const YAML::Node decoded = decode_message(definitions, "demo/msg/Defaults", bytes);
  EXPECT_EQ(decoded["gain"].Scalar(), "2.5");
  EXPECT_EQ(decoded["name"].Scalar(), "rover");
  EXPECT_EQ(decoded["values"].size(), 3u);
  DecodeOptions options;
  options.truncate_length = 2;
  const YAML::Node cut = decode_message(definitions, "demo/msg/Defaults", bytes, options);
  ASSERT_EQ(cut["values"].size(), 3u);
  EXPECT_EQ(cut["values"][1].Scalar(), "5");
  EXPECT_EQ(cut["values"][2].Scalar(), "...");
}

TEST(MessageYaml, BadYamlIsRefusedNamingTheField) {
  auto definitions = definitions_with({{"demo/msg/Point", "float64 x\n"},
                                       {"demo/msg/Limits", "uint8 level\nint8[2] pair\nstring<=3 tag\nPoint p\nbool on\n"}});
  auto encode = [&](const std::string& yaml) { return [&definitions, yaml] {
    encode_message(definitions, "demo/msg/Limits", YAML::Load(yaml)); }; };
  EXPECT_NE(expect_error(encode("{levle: 1}")).find("no field 'levle'"), std::string::npos);
  EXPECT_NE(expect_error(encode("{level: 256}")).find("level: '256' is not a uint8"), std::string::npos);
  EXPECT_NE(expect_error(encode("{level: -1}")).find("level"), std::string::npos);
  EXPECT_NE(expect_error(encode("{pair: [1, 2, 3]}")).find("pair: 3 elements for an array of 2"), std::string::npos);
  EXPECT_NE(expect_error(encode("{tag: long}")).find("tag: a string of 4 bytes"), std::string::npos);
  EXPECT_NE(expect_error(encode("{p: {x: abc}}")).find("p.x: 'abc' is not a float64"), std::string::npos);
  EXPECT_NE(expect_error(encode("{p: 3}")).find("p: expected a mapping"), std::string::npos);
  EXPECT_NE(expect_error(encode("{on: maybe}")).find("on: 'maybe' is not a bool"), std::string::npos);
  EXPECT_NE(expect_error(encode("[1, 2]")).find("expected a mapping"), std::string::npos);
}

TEST(MessageYaml, TruncatedOrMalformedSamplesAreErrorsNotOverreads) {
  auto definitions = definitions_with({{"demo/msg/Blob", "string name\nfloat64[] values\nbool flag\n"}});
  const auto good = encode_message(definitions, "demo/msg/Blob", YAML::Load("{name: abc, values: [1, 2, 3], flag: true}"));
  // Every prefix of a good sample is refused.
  for (size_t size = 0; size < good.size(); ++size) {
    const std::vector<uint8_t> cut(good.begin(), good.begin() + static_cast<long>(size));
    EXPECT_THROW(decode_message(definitions, "demo/msg/Blob", cut), MessageYamlError) << size << " bytes";
  }
  // A sequence count far beyond the sample, and a bool byte that is not 0 or 1.
  std::vector<uint8_t> huge_count = good;
  huge_count[12] = 0xFF;  // low byte of the values count (after "abc\0" at 4..11)
  huge_count[15] = 0x7F;
  EXPECT_NE(expect_error([&] { decode_message(definitions, "demo/msg/Blob", huge_count); }).find("cannot fit"),
            std::string::npos);
  std::vector<uint8_t> bad_bool = good;
  bad_bool.back() = 2;
  EXPECT_NE(expect_error([&] { decode_message(definitions, "demo/msg/Blob", bad_bool); }).find("flag: byte 2"),
            std::string::npos);
}
