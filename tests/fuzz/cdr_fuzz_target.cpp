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

std::vector<unsigned char> serialized_or_fail(const FuzzedType& fuzzed, eprosima::fastdds::dds::TopicDataType& type,
                                              void* sample) {
  auto bytes = serialized(type, sample);
  if (!bytes) fail(fuzzed, "a decoded message does not serialize");
  return std::move(*bytes);
}

// As a DataReader hands the bytes of a sample to its type support.
bool deserializes(eprosima::fastdds::dds::TopicDataType& type, const unsigned char* bytes, size_t size, void* sample) {
  SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, bytes, size);
  payload.length = uint32_t(size);
  return type.deserialize(&payload, sample);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<FuzzedType>& types = package_types();
  if (size < 1 || types.empty()) return 0;
  const FuzzedType& fuzzed = types[data[0] % types.size()];
  const auto type = fuzzed.make();
  void* first = type->createData();
  if (deserializes(*type, data + 1, size - 1, first)) {
    const std::vector<unsigned char> bytes = serialized_or_fail(fuzzed, *type, first);
    void* second = type->createData();
    if (!deserializes(*type, bytes.data(), bytes.size(), second)) {
      fail(fuzzed, "its own serialization of a decoded message is refused");
    }
    if (serialized_or_fail(fuzzed, *type, second) != bytes) fail(fuzzed, "decoding its own serialization changed the message");
    type->deleteData(second);
  }
  type->deleteData(first);
  return 0;
}
