// The types of one interface package, generated per fuzz target (package_types.cpp.in).
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <memory>
#include <vector>

struct FuzzedType {
  const char* name;  // "std_msgs/String"
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> (*make)();
};

const std::vector<FuzzedType>& package_types();
