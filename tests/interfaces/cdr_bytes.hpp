// Serialization through a type's Fast DDS TopicDataType: the exact bytes that go on
// the wire (encapsulation header included), and back.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rtgnav_tests {

using Bytes = std::vector<uint8_t>;

template <typename PubSubType, typename Message>
Bytes serialize(const Message& message) {
  PubSubType type;
  Message copy = message;  // TopicDataType takes a non-const void*
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  if (!type.serialize(&copy, &payload)) throw std::runtime_error("serialize failed");
  return Bytes(payload.data, payload.data + payload.length);
}

template <typename PubSubType, typename Message>
Message deserialize(const Bytes& bytes) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<uint32_t>(bytes.size());
  Message message;
  if (!type.deserialize(&payload, &message)) throw std::runtime_error("deserialize failed");
  return message;
}

// "00 01 00 00 | 06 00 ..." style dump for readable assertion failures.
inline std::string hex(const Bytes& bytes) {
  std::ostringstream out;
  for (size_t i = 0; i < bytes.size(); ++i) {
    if (i > 0) out << ((i % 16 == 0) ? "\n" : " ");
    out << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(bytes[i]);
  }
  return out.str();
}

}  // namespace rtgnav_tests
