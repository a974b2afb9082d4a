// rtgnav_core's generic codec (message_yaml.hpp, driven by the installed .msg files)
// against the code fastddsgen generated, for every type of every interface package:
//  - a default sample serialized by the generated type decodes, and encodes back to the
//    same bytes;
//  - a populated sample built from the definition alone (strings of several lengths,
//    sequences, nested messages, so every alignment case appears), encoded by the codec,
//    is read by the generated type and re-serialized by it to the same bytes.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "all_interface_types.hpp"
#include "rtgnav_core/message_yaml.hpp"

using namespace rtgnav;

namespace {

std::vector<uint8_t> serialize(eprosima::fastdds::dds::TopicDataType& type, void* data) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  std::fill(payload.data, payload.data + payload.max_size, 0);  // Fast CDR leaves padding unwritten
  EXPECT_TRUE(type.serialize(data, &payload));
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

bool deserialize(eprosima::fastdds::dds::TopicDataType& type, const std::vector<uint8_t>& bytes, void* data) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<uint32_t>(bytes.size());
  return type.deserialize(&payload, data);
}

YAML::Node populated(MessageDefinitions& definitions, const std::string& type_name, int& counter);

YAML::Node element(MessageDefinitions& definitions, const FieldDefinition& field, int& counter) {
  ++counter;
  switch (field.type) {
    case FieldType::Bool: return YAML::Node(counter % 2 == 0);
    case FieldType::Float32: case FieldType::Float64: return YAML::Node(counter + 0.25);
    case FieldType::String: case FieldType::WString: {
      size_t length = static_cast<size_t>(counter % 6);
      if (field.string_bound > 0) length = std::min(length, field.string_bound);
      return YAML::Node(std::string(length, static_cast<char>('a' + counter % 26)));
    }
    case FieldType::Message: return populated(definitions, field.message_type, counter);
    default: return YAML::Node(counter % 100);  // fits every integer type
  }
}

YAML::Node populated(MessageDefinitions& definitions, const std::string& type_name, int& counter) {
  YAML::Node message(YAML::NodeType::Map);
  for (const FieldDefinition& field : definitions.get(type_name).fields) {
    if (field.array == FieldDefinition::Array::None) {
      message[field.name] = element(definitions, field, counter);
      continue;
    }
    size_t count = field.array == FieldDefinition::Array::Fixed ? field.array_size : 1 + counter % 3;
    if (field.array == FieldDefinition::Array::Bounded) count = std::min(count, field.array_size);
    YAML::Node list(YAML::NodeType::Sequence);
    for (size_t i = 0; i < count; ++i) list.push_back(element(definitions, field, counter));
    message[field.name] = list;
  }
  return message;
}

}  // namespace

TEST(MessageYamlAllTypes, DefaultSamplesDecodeAndEncodeToTheGeneratedBytes) {
  MessageDefinitions definitions;
  ASSERT_GT(all_interface_types().size(), 40u);
  for (const InterfaceType& interface_type : all_interface_types()) {
    const std::string type_name = interface_type.package + "/msg/" + interface_type.name;
    SCOPED_TRACE(type_name);
    auto type = interface_type.make_type();
    void* data = type->createData();
    const std::vector<uint8_t> generated = serialize(*type, data);
    const YAML::Node decoded = decode_message(definitions, type_name, generated);
    EXPECT_EQ(encode_message(definitions, type_name, decoded), generated);
    EXPECT_EQ(encode_message(definitions, type_name, YAML::Load(yaml_text(decoded))), generated);
    type->deleteData(data);
  }
}

TEST(MessageYamlAllTypes, PopulatedSamplesAreReadAndWrittenAlikeByTheGeneratedTypes) {
  MessageDefinitions definitions;
  for (const InterfaceType& interface_type : all_interface_types()) {
    const std::string type_name = interface_type.package + "/msg/" + interface_type.name;
    SCOPED_TRACE(type_name);
    int counter = 0;
    const std::vector<uint8_t> ours = encode_message(definitions, type_name, populated(definitions, type_name, counter));
    auto type = interface_type.make_type();
    void* data = type->createData();
    ASSERT_TRUE(deserialize(*type, ours, data));
    EXPECT_EQ(serialize(*type, data), ours);
    // And what the echo prints parses back to the same sample.
    EXPECT_EQ(encode_message(definitions, type_name, YAML::Load(yaml_text(decode_message(definitions, type_name, ours)))),
              ours);
    type->deleteData(data);
  }
}
