// libFuzzer target for one interface package's types, as rtgnav registers them
// (rtgnav::RefusingMalformed over the generated type support). The first byte picks the
// type, the rest is the serialized payload (encapsulation header first) a DataReader would
// hand to deserialize. Each input must be refused or decoded, never an exception out of
// deserialize (libFuzzer reports it) nor a read outside the payload (AddressSanitizer);
// a decoded message must serialize again, and its bytes must decode to a message that
// serializes to the same bytes (compared as bytes: a fuzzed double is often NaN).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "package_types.hpp"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

[[noreturn]] void fail(const FuzzedType& type, const char* what) {
  std::fprintf(stderr, "%s: %s\n", type.name, what);
  std::abort();
}

std::vector<unsigned char> serialized(const FuzzedType& fuzzed, eprosima::fastdds::dds::TopicDataType& type,
                                      void* sample) {
  SerializedPayload_t payload(type.getSerializedSizeProvider(sample)());
  if (!type.serialize(sample, &payload)) fail(fuzzed, "a decoded message does not serialize");
  return {payload.data, payload.data + payload.length};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<FuzzedType>& types = package_types();
  if (size < 1 || types.empty()) return 0;
  const FuzzedType& fuzzed = types[data[0] % types.size()];
  const auto type = fuzzed.make();
  SerializedPayload_t payload(uint32_t(size - 1));
  if (size > 1) std::memcpy(payload.data, data + 1, size - 1);
  payload.length = uint32_t(size - 1);
  void* first = type->createData();
  if (type->deserialize(&payload, first)) {
    const std::vector<unsigned char> bytes = serialized(fuzzed, *type, first);
    SerializedPayload_t again(uint32_t(bytes.size()));
    std::memcpy(again.data, bytes.data(), bytes.size());
    again.length = uint32_t(bytes.size());
    void* second = type->createData();
    if (!type->deserialize(&again, second)) fail(fuzzed, "its own serialization of a decoded message is refused");
    if (serialized(fuzzed, *type, second) != bytes) fail(fuzzed, "decoding its own serialization changed the message");
    type->deleteData(second);
  }
  type->deleteData(first);
  return 0;
}
