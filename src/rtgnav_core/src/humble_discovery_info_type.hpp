// ros_discovery_info as ROS 2 Humble (and earlier) encodes it: the same DDS type name,
// rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_, but every gid is uint8[24] on the
// wire (the 16-byte GUID, then 8 zero bytes) where Iron and later use char[16].
// Selected with ContextOptions::gid_size = 24 or RTGNAV_GID_SIZE=24 (internal header).
#pragma once

#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"

namespace rtgnav {

class HumbleParticipantEntitiesInfoType : public rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType {
 public:
  static constexpr size_t kGidSize = 24;
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
};

}  // namespace rtgnav
