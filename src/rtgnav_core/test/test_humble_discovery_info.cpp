// ros_discovery_info in ROS 2 Humble's layout (24-byte gids): the exact bytes, and two
// contexts set to it finding each other's nodes.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "humble_discovery_info_type.hpp"
#include "rtgnav_core/node.hpp"
#include "rtgnav_testing/child_process.hpp"

namespace {

TEST(HumbleDiscoveryInfo, EncodesGidsAsTwentyFourBytes) {
  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  for (uint8_t i = 0; i < 16; ++i) info.gid().data()[i] = static_cast<uint8_t>(i + 1);
  rmw_dds_common::msg::NodeEntitiesInfo node;
  node.node_namespace("/");
  node.node_name("talker");
  rmw_dds_common::msg::Gid writer;
  writer.data().fill(0xaa);
  node.writer_gid_seq().push_back(writer);
  info.node_entities_info_seq().push_back(node);

  std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00};   // CDR_LE
  for (uint8_t i = 1; i <= 16; ++i) expected.push_back(i);     // 0: GUID
  expected.insert(expected.end(), 8, 0x00);                    // 16: Humble's padding to 24
  const std::vector<uint8_t> rest = {
      0x01, 0x00, 0x00, 0x00,                                  // 24: one node
      0x02, 0x00, 0x00, 0x00, '/', 0x00, 0x00, 0x00,           // 28: "/" + padding
      0x07, 0x00, 0x00, 0x00, 't', 'a', 'l', 'k', 'e', 'r', 0x00, 0x00,  // 36: "talker" + padding
      0x00, 0x00, 0x00, 0x00,                                  // 48: no readers
      0x01, 0x00, 0x00, 0x00,                                  // 52: one writer
  };
  expected.insert(expected.end(), rest.begin(), rest.end());
  expected.insert(expected.end(), 16, 0xaa);                   // 56: writer GUID
  expected.insert(expected.end(), 8, 0x00);                    // 72: padding to 24

  rtgnav::HumbleParticipantEntitiesInfoType type;
  EXPECT_EQ(type.getName(), std::string("rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"));
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&info)());
  ASSERT_TRUE(type.serialize(&info, &payload));
  EXPECT_EQ(std::vector<uint8_t>(payload.data, payload.data + payload.length), expected);

  rmw_dds_common::msg::ParticipantEntitiesInfo decoded;
  ASSERT_TRUE(type.deserialize(&payload, &decoded));
  EXPECT_EQ(decoded, info);
}

TEST(HumbleDiscoveryInfo, ContextsWithTwentyFourByteGidsSeeEachOthersNodes) {
  rtgnav_test::isolate_dds();
  rtgnav::ContextOptions options;
  options.gid_size = 24;
  auto first = rtgnav::Context::make(options);
  auto second = rtgnav::Context::make(options);
  EXPECT_EQ(first->gid_size(), 24u);
  rtgnav::Node node("humble_node", rtgnav::NodeOptions().with_context(first));
  EXPECT_TRUE(rtgnav_test::wait_until([&] {
    for (const auto& name : second->graph().node_names()) {
      if (name.name == "humble_node") return true;
    }
    return false;
  }));
}

TEST(HumbleDiscoveryInfo, BadGidSizeIsAnErrorNamingIt) {
  rtgnav::ContextOptions options;
  options.enable_dds = false;
  options.gid_size = 20;
  try {
    rtgnav::Context::make(options);
    FAIL() << "gid size 20 must be rejected";
  } catch (const rtgnav::ContextError& error) {
    EXPECT_NE(std::string(error.what()).find("gid size 20"), std::string::npos) << error.what();
  }
}

}  // namespace
