// "a, b, c": what the tools' messages and listings print for a list of names.
#pragma once

#include <string>

namespace rtgnav_tools {

// The items of a range (strings), or text(item) for each, with ", " between them.
template <typename Range, typename Text>
std::string joined(const Range& items, Text text) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + std::string(text(item));
  return out;
}

template <typename Range>
std::string joined(const Range& items) {
  return joined(items, [](const auto& item) -> const auto& { return item; });
}

}  // namespace rtgnav_tools
