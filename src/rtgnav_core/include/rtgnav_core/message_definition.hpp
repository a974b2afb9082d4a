// ROS 2 message definitions (.msg) read at run time, as rosidl reads them, for what must
// handle a type it was not compiled with: `rtgnav topic echo` and `topic pub`, generic
// publishers and subscriptions. A type "pkg/msg/Name" is the file
// <prefix>/share/<pkg>/msg/<Name>.msg under the prefixes of RTGNAV_INTERFACE_PATH,
// AMENT_PREFIX_PATH and CMAKE_PREFIX_PATH (colcon's install/setup.bash sets the last).
#pragma once

#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rtgnav {

enum class FieldType {
  Bool, Byte, Char, Float32, Float64, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64,
  String, WString, Message
};

struct FieldDefinition {
  enum class Array { None, Fixed, Bounded, Unbounded };
  std::string name;
  FieldType type = FieldType::Int32;
  std::string message_type;   // "pkg/msg/Name" when type is Message
  Array array = Array::None;
  size_t array_size = 0;      // Fixed: the length; Bounded: the bound
  size_t string_bound = 0;    // string<=N: N; 0 unbounded
  std::string default_value;  // as written after the name ("" none)
};

struct MessageDefinition {
  std::string type_name;  // "pkg/msg/Name"
  std::string file;       // where it was read from
  std::vector<FieldDefinition> fields;  // an empty .msg gets rosidl's one uint8 placeholder
};

// A definition that cannot be found or parsed; the message names the type, file and line.
struct MessageDefinitionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "pkg/Name" or "pkg/msg/Name" -> "pkg/msg/Name"; throws MessageDefinitionError otherwise.
std::string normalize_message_type(const std::string& type_name);
const char* field_type_name(FieldType type);  // "float64", "string", ... ("" for Message)

class MessageDefinitions {
 public:
  // prefixes: install prefixes to search; empty: the environment's (see above).
  explicit MessageDefinitions(std::vector<std::string> prefixes = {});

  // The definition of "pkg/msg/Name" (read once, then cached; references stay valid).
  const MessageDefinition& get(const std::string& type_name);
  // Parses .msg text; nested types without a package are the message's own package.
  static MessageDefinition parse(const std::string& type_name, const std::string& text,
                                 const std::string& file = "<text>");
  // Adds (or replaces) a definition, e.g. one parsed from text in a test.
  void add(MessageDefinition definition);
  const std::vector<std::string>& prefixes() const { return prefixes_; }

 private:
  std::vector<std::string> prefixes_;
  std::map<std::string, MessageDefinition> cache_;
};

}  // namespace rtgnav
