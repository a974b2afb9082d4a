#include "humble_discovery_info_type.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <array>

namespace rtgnav {
namespace {

using rmw_dds_common::msg::ParticipantEntitiesInfo;
using Wide = std::array<uint8_t, HumbleParticipantEntitiesInfoType::kGidSize>;

void write_gid(eprosima::fastcdr::Cdr& cdr, const rmw_dds_common::msg::Gid& gid) {
  Wide wide{};  // GUID first, zero padding after, as rmw_fastrtps (Humble) fills it
  std::copy(gid.data().begin(), gid.data().end(), wide.begin());
  cdr.serializeArray(wide.data(), wide.size());
}

rmw_dds_common::msg::Gid read_gid(eprosima::fastcdr::Cdr& cdr) {
  Wide wide{};
  cdr.deserializeArray(wide.data(), wide.size());
  rmw_dds_common::msg::Gid gid;
  std::copy(wide.begin(), wide.begin() + gid.data().size(), gid.data().begin());
  return gid;
}

void write_gids(eprosima::fastcdr::Cdr& cdr, const std::vector<rmw_dds_common::msg::Gid>& gids) {
  cdr << static_cast<uint32_t>(gids.size());
  for (const auto& gid : gids) write_gid(cdr, gid);
}

std::vector<rmw_dds_common::msg::Gid> read_gids(eprosima::fastcdr::Cdr& cdr) {
  uint32_t count = 0;
  cdr >> count;
  std::vector<rmw_dds_common::msg::Gid> gids;
  for (uint32_t i = 0; i < count; ++i) gids.push_back(read_gid(cdr));
  return gids;
}

}  // namespace

bool HumbleParticipantEntitiesInfoType::serialize(void* data,
                                                  eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& info = *static_cast<const ParticipantEntitiesInfo*>(data);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  payload->encapsulation = cdr.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
  try {
    cdr.serialize_encapsulation();
    write_gid(cdr, info.gid());
    cdr << static_cast<uint32_t>(info.node_entities_info_seq().size());
    for (const auto& node : info.node_entities_info_seq()) {
      cdr << node.node_namespace().to_string() << node.node_name().to_string();
      write_gids(cdr, node.reader_gid_seq());
      write_gids(cdr, node.writer_gid_seq());
    }
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  }
  payload->length = static_cast<uint32_t>(cdr.getSerializedDataLength());
  return true;
}

bool HumbleParticipantEntitiesInfoType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload,
                                                    void* data) {
  auto& info = *static_cast<ParticipantEntitiesInfo*>(data);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    info.gid(read_gid(cdr));
    uint32_t node_count = 0;
    cdr >> node_count;
    info.node_entities_info_seq().clear();
    for (uint32_t i = 0; i < node_count; ++i) {
      rmw_dds_common::msg::NodeEntitiesInfo node;
      std::string node_namespace, node_name;
      cdr >> node_namespace >> node_name;
      node.node_namespace(node_namespace);
      node.node_name(node_name);
      node.reader_gid_seq(read_gids(cdr));
      node.writer_gid_seq(read_gids(cdr));
      info.node_entities_info_seq().push_back(node);
    }
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  }
  return true;
}

std::function<uint32_t()> HumbleParticipantEntitiesInfoType::getSerializedSizeProvider(void* data) {
  return [data]() -> uint32_t {
    // An upper bound: every field at its worst alignment (3 bytes of padding each).
    const auto& info = *static_cast<const ParticipantEntitiesInfo*>(data);
    size_t size = 4 + kGidSize + 3 + 4;
    for (const auto& node : info.node_entities_info_seq()) {
      size += 3 + 4 + node.node_namespace().size() + 1 + 3 + 4 + node.node_name().size() + 1;
      size += 3 + 4 + kGidSize * node.reader_gid_seq().size() + 4 + kGidSize * node.writer_gid_seq().size();
    }
    return static_cast<uint32_t>(size);
  };
}

}  // namespace rtgnav
