// A message as its serialized bytes: XCDR1 with the 4-byte encapsulation header, as a
// DataWriter of the generated type puts it on the wire (rclcpp's SerializedMessage). Generic
// publishers and subscriptions (Node::create_generic_publisher / _subscription) carry these
// for any type name, with a Fast DDS type support that copies the bytes as they are.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace rtgnav {

struct SerializedMessage {
  std::vector<uint8_t> data;
};

// A Fast DDS type support for `dds_type_name` whose samples are SerializedMessage.
eprosima::fastdds::dds::TopicDataType* make_serialized_message_type(const std::string& dds_type_name);

}  // namespace rtgnav
