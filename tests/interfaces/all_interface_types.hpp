// Every type of every interface package, for tests that must cover them all.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

struct InterfaceType {
  std::string package;
  std::string name;
  std::function<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>()> make_type;
  // As rtgnav registers it (rtgnav::RefusingMalformed around the generated one).
  std::function<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>()> make_rtgnav_type;
};

const std::vector<InterfaceType>& all_interface_types();
