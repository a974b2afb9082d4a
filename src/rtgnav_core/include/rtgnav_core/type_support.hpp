// Ties a message class to its Fast DDS type support. The generated "<pkg>/msg/<name>.hpp"
// headers specialise MessageTypeSupport<T> for each message type.
#pragma once

#include <type_traits>

namespace rtgnav {

template <typename Message> struct MessageTypeSupport;

template <typename Message, typename = void>
struct has_type_support : std::false_type {};
template <typename Message>
struct has_type_support<Message, std::void_t<typename MessageTypeSupport<Message>::PubSubType>>
    : std::true_type {};

}  // namespace rtgnav
