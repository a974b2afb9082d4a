// A generated Fast DDS type support whose deserialize refuses every payload Fast-CDR throws
// on. The generated one catches only a buffer too short (NotEnoughMemoryException): a bool
// byte that is neither 0 nor 1 (BadParamException) got out of it, and an exception out of
// deserialize comes out of DataReader::take, in the reader's executor. Refused, Fast DDS
// drops the sample as it drops any it cannot deserialize. (tests/interfaces/test_malformed_cdr.cpp)
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <exception>

namespace rtgnav {

template <typename GeneratedPubSubType>
class RefusingMalformed : public GeneratedPubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return GeneratedPubSubType::deserialize(payload, data);
    } catch (const std::exception&) {  // Fast-CDR's exceptions, std::bad_alloc
      return false;
    }
  }
};

}  // namespace rtgnav
