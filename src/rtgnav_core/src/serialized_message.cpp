#include "rtgnav_core/serialized_message.hpp"

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstring>

namespace rtgnav {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

class SerializedMessageType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit SerializedMessageType(const std::string& dds_type_name) {
    setName(dds_type_name.c_str());
    m_typeSize = 1024;  // the first size readers reserve; larger samples reallocate
    m_isGetKeyDefined = false;
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto& message = *static_cast<const SerializedMessage*>(data);
    if (message.data.size() < 4 || message.data.size() > payload->max_size) return false;
    std::memcpy(payload->data, message.data.data(), message.data.size());
    payload->length = static_cast<uint32_t>(message.data.size());
    payload->encapsulation = message.data[1] == 0 ? CDR_BE : CDR_LE;  // the header's second byte
    return true;
  }

  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto& message = *static_cast<SerializedMessage*>(data);
    message.data.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data]() { return static_cast<uint32_t>(static_cast<const SerializedMessage*>(data)->data.size()); };
  }

  void* createData() override { return new SerializedMessage(); }
  void deleteData(void* data) override { delete static_cast<SerializedMessage*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace

eprosima::fastdds::dds::TopicDataType* make_serialized_message_type(const std::string& dds_type_name) {
  return new SerializedMessageType(dds_type_name);
}

}  // namespace rtgnav
