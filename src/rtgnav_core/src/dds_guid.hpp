// Conversions between Fast DDS GUIDs and rtgnav's 16-byte Gid (internal header).
#pragma once

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/InstanceHandle.h>

#include <algorithm>

#include "rtgnav_core/graph.hpp"

namespace rtgnav {

inline Gid to_gid(const eprosima::fastrtps::rtps::GUID_t& guid) {
  Gid gid{};
  std::copy(guid.guidPrefix.value, guid.guidPrefix.value + 12, gid.begin());
  std::copy(guid.entityId.value, guid.entityId.value + 4, gid.begin() + 12);
  return gid;
}

inline Gid to_gid(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  return to_gid(eprosima::fastrtps::rtps::iHandle2GUID(handle));
}

inline std::array<uint8_t, 12> guid_prefix_of(const Gid& gid) {
  std::array<uint8_t, 12> prefix{};
  std::copy(gid.begin(), gid.begin() + 12, prefix.begin());
  return prefix;
}

}  // namespace rtgnav
