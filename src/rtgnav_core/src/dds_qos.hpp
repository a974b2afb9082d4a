// rtgnav::QoS -> Fast DDS DataWriterQos / DataReaderQos (internal header), as rmw_fastrtps
// maps rmw_qos_profile_t: SystemDefault keeps Fast DDS's own default for that policy.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "rtgnav_core/qos.hpp"

namespace rtgnav {

template <typename DdsQos>
void apply_qos(const QoS& qos, DdsQos& dds_qos) {
  namespace dds = eprosima::fastdds::dds;
  if (qos.reliability() != Reliability::SystemDefault) {
    dds_qos.reliability().kind = qos.reliability() == Reliability::Reliable
                                     ? dds::RELIABLE_RELIABILITY_QOS
                                     : dds::BEST_EFFORT_RELIABILITY_QOS;
  }
  if (qos.durability() != Durability::SystemDefault) {
    dds_qos.durability().kind = qos.durability() == Durability::TransientLocal
                                    ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                    : dds::VOLATILE_DURABILITY_QOS;
  }
  if (qos.history() == History::KeepAll) {
    dds_qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  } else if (qos.history() == History::KeepLast) {
    dds_qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    dds_qos.history().depth = static_cast<int32_t>(qos.depth());
  }
  // Unbounded ROS types (strings, sequences): samples grow as needed, as rmw_fastrtps sets.
  dds_qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  // No data sharing, as rmw_fastrtps sets: Fast DDS's default (automatic) shares the
  // writer's pool with readers on the host for plain types (std_msgs/UInt32, Clock, ...),
  // and a reader slower than a burst lost samples the writer reused: 70-320 of 10,000
  // reliable keep-all messages acknowledged but never taken (DdsTest.TenThousand...).
  dds_qos.data_sharing().off();
}

inline eprosima::fastdds::dds::DataWriterQos to_writer_qos(const QoS& qos) {
  eprosima::fastdds::dds::DataWriterQos dds_qos = eprosima::fastdds::dds::DATAWRITER_QOS_DEFAULT;
  apply_qos(qos, dds_qos);
  return dds_qos;
}

inline eprosima::fastdds::dds::DataReaderQos to_reader_qos(const QoS& qos) {
  eprosima::fastdds::dds::DataReaderQos dds_qos = eprosima::fastdds::dds::DATAREADER_QOS_DEFAULT;
  apply_qos(qos, dds_qos);
  return dds_qos;
}

}  // namespace rtgnav
