// The types of one interface package, generated per fuzz target (package_types.cpp.in).
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <memory>
#include <optional>
#include <vector>

struct FuzzedType {
  const char* name;  // "std_msgs/String"
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> (*make)();
};

const std::vector<FuzzedType>& package_types();

// A sample serialized as a DataWriter would (encapsulation header first); nothing when the
// type support refuses it.
inline std::optional<std::vector<unsigned char>> serialized(eprosima::fastdds::dds::TopicDataType& type,
                                                            void* sample) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(sample)());
  if (!type.serialize(sample, &payload)) return std::nullopt;
  return std::vector<unsigned char>(payload.data, payload.data + payload.length);
}
