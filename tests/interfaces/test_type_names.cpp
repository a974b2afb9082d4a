// Every generated type registers the ROS 2 wire name pkg::msg::dds_::Name_, without a
// key, so ROS 2 readers match it.
#include <gtest/gtest.h>

#include <set>

#include "all_interface_types.hpp"

TEST(TypeNames, EveryTypeHasTheRos2WireName) {
  const auto& types = all_interface_types();
  std::set<std::string> packages;
  for (const auto& type : types) {
    const auto data_type = type.make_type();
    EXPECT_EQ(data_type->getName(), type.package + "::msg::dds_::" + type.name + "_");
    EXPECT_FALSE(data_type->m_isGetKeyDefined) << type.package << "/" << type.name;
    packages.insert(type.package);
  }
  EXPECT_EQ(packages.size(), 8u) << "every interface package is in the table";
  EXPECT_GE(types.size(), 40u);
}
