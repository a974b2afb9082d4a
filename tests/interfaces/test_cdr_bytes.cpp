// Byte-for-byte wire format of standard ROS 2 messages, against the XCDR1 little-endian
// encoding worked out by hand from the CDR rules:
//   - a 4-byte encapsulation header 00 01 00 00 (CDR_LE, no options);
//   - alignment counted from the first byte after it: each primitive aligned to its own
//     size (8 for float64 in XCDR1, not 4 as in XCDR2);
//   - strings: uint32 length including the terminating NUL, then the bytes and the NUL;
//   - sequences: uint32 element count, then the elements; fixed arrays: elements only;
//   - bool and uint8: one byte.
// Offsets in the comments are from the end of the encapsulation header.
#include <gtest/gtest.h>

#include <cstring>

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "cdr_bytes.hpp"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "sensor_msgs/msg/PointCloud2PubSubTypes.h"
#include "std_msgs/msg/StringPubSubTypes.h"

using rtgnav_tests::Bytes;
using rtgnav_tests::deserialize;
using rtgnav_tests::hex;
using rtgnav_tests::serialize;

namespace {

const Bytes kEncapsulationLittleEndian = {0x00, 0x01, 0x00, 0x00};

Bytes with_header(const Bytes& body) {
  Bytes all = kEncapsulationLittleEndian;
  all.insert(all.end(), body.begin(), body.end());
  return all;
}

#define EXPECT_BYTES_EQ(expected, actual) \
  EXPECT_EQ(expected, actual) << "expected:\n" << hex(expected) << "\nactual:\n" << hex(actual)

TEST(CdrBytes, StringHello) {
  std_msgs::msg::String message;
  message.data("hello");
  const Bytes expected = with_header({
      0x06, 0x00, 0x00, 0x00,              // 0: length 6 = "hello" + NUL
      'h', 'e', 'l', 'l', 'o', 0x00,       // 4
  });
  const Bytes actual = serialize<std_msgs::msg::StringPubSubType>(message);
  EXPECT_BYTES_EQ(expected, actual);
  const auto decoded =
      deserialize<std_msgs::msg::StringPubSubType, std_msgs::msg::String>(expected);
  EXPECT_EQ(decoded.data(), "hello");
}

TEST(CdrBytes, Twist) {
  geometry_msgs::msg::Twist message;
  message.linear().x(1.0);
  message.linear().y(-2.5);
  message.linear().z(0.125);
  message.angular().z(0.5);
  const Bytes expected = with_header({
      0, 0, 0, 0, 0, 0, 0xf0, 0x3f,  // 0: linear.x 1.0 = 0x3ff0000000000000
      0, 0, 0, 0, 0, 0, 0x04, 0xc0,  // 8: linear.y -2.5 = 0xc004000000000000
      0, 0, 0, 0, 0, 0, 0xc0, 0x3f,  // 16: linear.z 0.125 = 0x3fc0000000000000
      0, 0, 0, 0, 0, 0, 0, 0,        // 24: angular.x 0
      0, 0, 0, 0, 0, 0, 0, 0,        // 32: angular.y 0
      0, 0, 0, 0, 0, 0, 0xe0, 0x3f,  // 40: angular.z 0.5 = 0x3fe0000000000000
  });
  EXPECT_BYTES_EQ(expected, serialize<geometry_msgs::msg::TwistPubSubType>(message));
  const auto decoded =
      deserialize<geometry_msgs::msg::TwistPubSubType, geometry_msgs::msg::Twist>(expected);
  EXPECT_EQ(decoded, message);
}

TEST(CdrBytes, Clock) {
  rosgraph_msgs::msg::Clock message;
  message.clock().sec(1700000000);
  message.clock().nanosec(123456789);
  const Bytes expected = with_header({
      0x00, 0xf1, 0x53, 0x65,  // 0: sec 1700000000 = 0x6553f100
      0x15, 0xcd, 0x5b, 0x07,  // 4: nanosec 123456789 = 0x075bcd15
  });
  EXPECT_BYTES_EQ(expected, serialize<rosgraph_msgs::msg::ClockPubSubType>(message));
}

// A float64 after a 5-byte string: 7 bytes of padding to reach 8-byte alignment; and
// the Quaternion's .msg default w = 1.
TEST(CdrBytes, PoseStampedPadsToEightAndKeepsQuaternionDefault) {
  geometry_msgs::msg::PoseStamped message;
  message.header().stamp().sec(10);
  message.header().stamp().nanosec(500);
  message.header().frame_id("odom");
  message.pose().position().x(1.5);
  message.pose().position().y(-3.0);
  const Bytes expected = with_header({
      0x0a, 0x00, 0x00, 0x00,              // 0: stamp.sec 10
      0xf4, 0x01, 0x00, 0x00,              // 4: stamp.nanosec 500
      0x05, 0x00, 0x00, 0x00,              // 8: frame_id length 5
      'o', 'd', 'o', 'm', 0x00,            // 12
      0, 0, 0, 0, 0, 0, 0,                 // 17: padding to 24
      0, 0, 0, 0, 0, 0, 0xf8, 0x3f,        // 24: position.x 1.5
      0, 0, 0, 0, 0, 0, 0x08, 0xc0,        // 32: position.y -3.0
      0, 0, 0, 0, 0, 0, 0, 0,              // 40: position.z 0
      0, 0, 0, 0, 0, 0, 0, 0,              // 48: orientation.x 0
      0, 0, 0, 0, 0, 0, 0, 0,              // 56: orientation.y 0
      0, 0, 0, 0, 0, 0, 0, 0,              // 64: orientation.z 0
      0, 0, 0, 0, 0, 0, 0xf0, 0x3f,        // 72: orientation.w 1.0 (default)
  });
  EXPECT_BYTES_EQ(expected, serialize<geometry_msgs::msg::PoseStampedPubSubType>(message));
}

TEST(CdrBytes, PointCloud2WithTwoPoints) {
  sensor_msgs::msg::PointCloud2 cloud;
  cloud.header().stamp().sec(1);
  cloud.header().stamp().nanosec(2);
  cloud.header().frame_id("lidar");
  cloud.height(1);
  cloud.width(2);
  const char* names[] = {"x", "y", "z"};
  for (uint32_t i = 0; i < 3; ++i) {
    sensor_msgs::msg::PointField field;
    field.name(names[i]);
    field.offset(4 * i);
    field.datatype(sensor_msgs::msg::PointField_Constants::FLOAT32);
    field.count(1);
    cloud.fields().push_back(field);
  }
  cloud.is_bigendian(false);
  cloud.point_step(12);
  cloud.row_step(24);
  const float points[6] = {1.0f, 2.0f, 3.0f, -1.0f, 0.5f, 0.0f};
  cloud.data().resize(sizeof(points));
  std::memcpy(cloud.data().data(), points, sizeof(points));
  cloud.is_dense(true);

  const Bytes expected = with_header({
      0x01, 0x00, 0x00, 0x00,              // 0: stamp.sec 1
      0x02, 0x00, 0x00, 0x00,              // 4: stamp.nanosec 2
      0x06, 0x00, 0x00, 0x00,              // 8: frame_id length 6
      'l', 'i', 'd', 'a', 'r', 0x00,       // 12
      0x00, 0x00,                          // 18: padding to 20
      0x01, 0x00, 0x00, 0x00,              // 20: height 1
      0x02, 0x00, 0x00, 0x00,              // 24: width 2
      0x03, 0x00, 0x00, 0x00,              // 28: fields: 3 elements
      0x02, 0x00, 0x00, 0x00, 'x', 0x00,   // 32: name "x"
      0x00, 0x00,                          // 38: padding
      0x00, 0x00, 0x00, 0x00,              // 40: offset 0
      0x07,                                // 44: datatype FLOAT32
      0x00, 0x00, 0x00,                    // 45: padding
      0x01, 0x00, 0x00, 0x00,              // 48: count 1
      0x02, 0x00, 0x00, 0x00, 'y', 0x00,   // 52: name "y"
      0x00, 0x00,                          // 58
      0x04, 0x00, 0x00, 0x00,              // 60: offset 4
      0x07, 0x00, 0x00, 0x00,              // 64: FLOAT32 + padding
      0x01, 0x00, 0x00, 0x00,              // 68: count 1
      0x02, 0x00, 0x00, 0x00, 'z', 0x00,   // 72: name "z"
      0x00, 0x00,                          // 78
      0x08, 0x00, 0x00, 0x00,              // 80: offset 8
      0x07, 0x00, 0x00, 0x00,              // 84: FLOAT32 + padding
      0x01, 0x00, 0x00, 0x00,              // 88: count 1
      0x00,                                // 92: is_bigendian false
      0x00, 0x00, 0x00,                    // 93: padding
      0x0c, 0x00, 0x00, 0x00,              // 96: point_step 12
      0x18, 0x00, 0x00, 0x00,              // 100: row_step 24
      0x18, 0x00, 0x00, 0x00,              // 104: data: 24 bytes
      0x00, 0x00, 0x80, 0x3f,              // 108: 1.0f
      0x00, 0x00, 0x00, 0x40,              // 112: 2.0f
      0x00, 0x00, 0x40, 0x40,              // 116: 3.0f
      0x00, 0x00, 0x80, 0xbf,              // 120: -1.0f
      0x00, 0x00, 0x00, 0x3f,              // 124: 0.5f
      0x00, 0x00, 0x00, 0x00,              // 128: 0.0f
      0x01,                                // 132: is_dense true
  });
  const Bytes actual = serialize<sensor_msgs::msg::PointCloud2PubSubType>(cloud);
  EXPECT_BYTES_EQ(expected, actual);
  const auto decoded =
      deserialize<sensor_msgs::msg::PointCloud2PubSubType, sensor_msgs::msg::PointCloud2>(expected);
  EXPECT_EQ(decoded, cloud);
}

// ros_discovery_info as `ros2 node list` reads it: char[16] gid is a bare byte array,
// bounded strings serialize as plain strings.
TEST(CdrBytes, ParticipantEntitiesInfo) {
  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  for (uint8_t i = 0; i < 16; ++i) info.gid().data()[i] = static_cast<uint8_t>(i + 1);
  rmw_dds_common::msg::NodeEntitiesInfo node;
  node.node_namespace("/");
  node.node_name("talker");
  rmw_dds_common::msg::Gid writer;
  writer.data().fill(0xaa);
  node.writer_gid_seq().push_back(writer);
  info.node_entities_info_seq().push_back(node);

  Bytes body = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};  // 0: gid
  const Bytes rest = {
      0x01, 0x00, 0x00, 0x00,                       // 16: one node
      0x02, 0x00, 0x00, 0x00, '/', 0x00,            // 20: namespace "/"
      0x00, 0x00,                                   // 26: padding
      0x07, 0x00, 0x00, 0x00,                       // 28: name length 7
      't', 'a', 'l', 'k', 'e', 'r', 0x00,           // 32
      0x00,                                         // 39: padding
      0x00, 0x00, 0x00, 0x00,                       // 40: no readers
      0x01, 0x00, 0x00, 0x00,                       // 44: one writer
  };
  body.insert(body.end(), rest.begin(), rest.end());
  body.insert(body.end(), 16, 0xaa);                // 48: writer gid
  const Bytes expected = with_header(body);
  EXPECT_BYTES_EQ(expected,
                  serialize<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType>(info));
}

}  // namespace
