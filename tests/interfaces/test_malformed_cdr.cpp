// Malformed bytes on the wire (issue 12), for every type of every interface package as
// rtgnav registers it: each truncation of a serialized sample, and each 4-byte field of it
// set to 0xFFFFFFFF (a sequence or string length of 4 GiB, a bool byte of 0xFF), handed to
// deserialize as a DataReader would. Each must be decoded or refused (false), never an
// exception out of it (it came out of DataReader::take into the executor). The generated
// types alone let 2 of 4041 out (a bool byte of 0xFF in PointCloud2 and PowerStatus:
// rtgnav::RefusingMalformed says why). The address space is capped so that an allocation
// the bytes do not hold fails here instead of taking the machine's memory.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstring>
#include <string>

#include "all_interface_types.hpp"

using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

// What deserialize did with `bytes`: "decoded", "refused", or the exception that escaped.
std::string try_deserialize(eprosima::fastdds::dds::TopicDataType& type, const unsigned char* bytes, uint32_t length) {
  SerializedPayload_t payload(length);
  if (length > 0) std::memcpy(payload.data, bytes, length);
  payload.length = length;
  void* sample = type.createData();
  std::string outcome;
  try {
    outcome = type.deserialize(&payload, sample) ? "decoded" : "refused";
  } catch (const std::exception& error) {
    outcome = std::string("exception: ") + error.what();
  }
  type.deleteData(sample);
  return outcome;
}

}  // namespace

TEST(MalformedCdr, EveryTypeDecodesOrRefusesTruncatedAndOversizedPayloads) {
  rlimit cap{};
  ASSERT_EQ(0, getrlimit(RLIMIT_AS, &cap));
  cap.rlim_cur = rlim_t(4) << 30;  // 4 GiB: far over what the samples here need
  ASSERT_EQ(0, setrlimit(RLIMIT_AS, &cap));
  size_t cases = 0, escaped = 0;
  for (const auto& interface_type : all_interface_types()) {
    const auto type = interface_type.make_rtgnav_type();
    const std::string name = interface_type.package + "/" + interface_type.name;
    void* sample = type->createData();
    const uint32_t size = type->getSerializedSizeProvider(sample)();
    SerializedPayload_t serialized(size);
    ASSERT_TRUE(type->serialize(sample, &serialized)) << name;
    type->deleteData(sample);
    const std::vector<unsigned char> bytes(serialized.data, serialized.data + serialized.length);
    EXPECT_EQ(try_deserialize(*type, bytes.data(), uint32_t(bytes.size())), "decoded") << name;
    for (uint32_t length = 0; length < bytes.size(); ++length, ++cases) {
      const std::string outcome = try_deserialize(*type, bytes.data(), length);
      if (outcome.rfind("exception", 0) == 0) {
        ++escaped;
        ADD_FAILURE() << name << " truncated to " << length << " of " << bytes.size() << " bytes: " << outcome;
      }
    }
    for (size_t at = 4; at + 4 <= bytes.size(); at += 4, ++cases) {  // after the encapsulation header
      std::vector<unsigned char> oversized = bytes;
      std::memset(oversized.data() + at, 0xFF, 4);
      const std::string outcome = try_deserialize(*type, oversized.data(), uint32_t(oversized.size()));
      if (outcome.rfind("exception", 0) == 0) {
        ++escaped;
        ADD_FAILURE() << name << " with 0xFFFFFFFF at byte " << at << " of " << bytes.size() << ": " << outcome;
      }
    }
  }
  std::printf("%zu malformed payloads, %zu let an exception out\n", cases, escaped);
  EXPECT_GT(cases, 500u);
}
