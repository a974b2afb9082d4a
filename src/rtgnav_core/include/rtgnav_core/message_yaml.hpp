// Serialized messages <-> YAML, for any type with a .msg definition: the bytes are plain
// XCDR1 with its 4-byte encapsulation header, exactly as a DataWriter of the generated type
// puts them on the wire (Fast CDR does the encoding), and the YAML is what
// `ros2 topic echo` prints and `ros2 topic pub` reads. Decoding is bounded by the bytes
// given: a truncated or malformed sample is an error, never a read past its end.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_core/message_definition.hpp"

namespace rtgnav {

// Names the field path at fault: "pose.position.x: 'abc' is not a float64".
struct MessageYamlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DecodeOptions {
  // Sequences and arrays longer than this keep their first elements and then "..." (as
  // ros2 topic echo's --truncate-length); strings are cut the same way.
  size_t truncate_length = std::numeric_limits<size_t>::max();
};

// Scalars come out as text in ros2's form (1.0, 0.5, .nan, true); strings carry the tag
// "!!str" so that yaml_text() knows to quote "1.0" given as a string.
YAML::Node decode_message(MessageDefinitions& definitions, const std::string& type_name,
                          const std::vector<uint8_t>& serialized, const DecodeOptions& options = {});

// Fields not given take the .msg default or zero; an unknown field, a value of the wrong
// kind or out of range, a fixed array of the wrong length: MessageYamlError.
std::vector<uint8_t> encode_message(MessageDefinitions& definitions, const std::string& type_name,
                                    const YAML::Node& value);

// A decoded message as block YAML, laid out as ros2 topic echo prints it.
std::string yaml_text(const YAML::Node& message);

}  // namespace rtgnav
