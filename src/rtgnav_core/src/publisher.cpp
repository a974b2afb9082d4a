#include "rtgnav_core/publisher.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

#include <chrono>

#include "dds_guid.hpp"
#include "dds_qos.hpp"
#include "rtgnav_core/logger.hpp"

namespace fdds = eprosima::fastdds::dds;

namespace rtgnav {
namespace {

// How long publish() on a reliable keep-all topic waits for the readers to make room.
constexpr double kKeepAllBlockingS = 5.0;

}  // namespace

// Counts the readers of other participants that matched, so volatile samples nobody
// outside this Context would read are never serialized.
struct PublisherBase::WriterListener : fdds::DataWriterListener {
  explicit WriterListener(std::array<uint8_t, 12> own_prefix) : own_prefix(own_prefix) {}
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override {
    const Gid reader = to_gid(status.last_subscription_handle);
    if (guid_prefix_of(reader) == own_prefix) return;
    std::lock_guard<std::mutex> lock(mutex);
    if (status.current_count_change > 0) {
      remote_readers.insert(reader);
    } else if (status.current_count_change < 0) {
      remote_readers.erase(reader);
    }
  }
  size_t remote_count() const {
    std::lock_guard<std::mutex> lock(mutex);
    return remote_readers.size();
  }
  std::array<uint8_t, 12> own_prefix;
  mutable std::mutex mutex;
  std::set<Gid> remote_readers;
};

PublisherBase::PublisherBase(std::shared_ptr<Context> context, const NodeName& node,
                             const std::string& topic_name, const std::string& dds_type_name,
                             fdds::Topic* topic, const QoS& qos, bool use_intra_process)
    : context_(std::move(context)), node_(node), topic_name_(topic_name),
      type_name_(ros_type_from_dds(dds_type_name)), qos_(qos), use_intra_process_(use_intra_process) {
  if (use_intra_process_) {
    intra_process_id_ = context_->intra_process().add_publisher(topic_name_, dds_type_name, qos_);
  }
  if (context_->dds_enabled()) {
    listener_ = std::make_unique<WriterListener>(
        guid_prefix_of(to_gid(context_->participant()->guid())));
    writer_ = context_->dds_publisher()->create_datawriter(topic, to_writer_qos(qos_), listener_.get(),
                                                           fdds::StatusMask::publication_matched());
    if (writer_ == nullptr) {
      throw ContextError("cannot create a DDS writer for '" + topic_name_ + "' with QoS " + qos_.to_string() +
                         context_->permission_hint("publish"));
    }
    gid_ = to_gid(writer_->guid());
    if (use_intra_process_) context_->add_intra_process_writer(gid_);
  }
  if (!context_->dds_enabled()) gid_ = context_->graph().make_synthetic_gid();
  EndpointInfo endpoint;
  endpoint.gid = gid_;
  endpoint.is_publisher = true;
  endpoint.topic_name = topic_name_;
  endpoint.type_name = type_name_;
  endpoint.reliability = qos_.reliability() == Reliability::BestEffort ? "best_effort" : "reliable";
  endpoint.durability = qos_.durability() == Durability::TransientLocal ? "transient_local" : "volatile";
  endpoint.local = true;
  context_->graph().add_endpoint(node_, endpoint);
}

PublisherBase::~PublisherBase() {
  context_->graph().remove_endpoint(node_, gid_);
  if (use_intra_process_) context_->intra_process().remove_publisher(intra_process_id_);
  if (writer_ != nullptr) {
    if (use_intra_process_) context_->remove_intra_process_writer(gid_);
    context_->dds_publisher()->delete_datawriter(writer_);
  }
}

size_t PublisherBase::get_intra_process_subscription_count() const {
  return use_intra_process_ ? context_->intra_process().matching_subscription_count(intra_process_id_) : 0;
}

size_t PublisherBase::get_remote_subscription_count() const {
  return listener_ ? listener_->remote_count() : 0;
}

size_t PublisherBase::get_subscription_count() const {
  return get_intra_process_subscription_count() + get_remote_subscription_count();
}

bool PublisherBase::needs_intra_process_copy() const {
  return use_intra_process_ && (qos_.durability() == Durability::TransientLocal ||
                                get_intra_process_subscription_count() > 0);
}

bool PublisherBase::dds_write_needed() const {
  if (writer_ == nullptr) return false;
  // Without intra-process delivery, local readers read over DDS too; transient-local
  // samples must be kept for readers that join later.
  return !use_intra_process_ || qos_.durability() == Durability::TransientLocal ||
         listener_->remote_count() > 0;
}

void PublisherBase::publish_shared(const std::shared_ptr<const void>& message, const void* raw) {
  if (use_intra_process_) context_->intra_process().publish(intra_process_id_, message);
  write_to_dds(raw);
}

void PublisherBase::publish_serialized_only(const void* raw) { write_to_dds(raw); }

bool PublisherBase::wait_for_acknowledgments(double timeout_s) {
  if (writer_ == nullptr) return true;
  const auto timeout = eprosima::fastrtps::Duration_t(timeout_s);
  return writer_->wait_for_acknowledgments(timeout) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

void PublisherBase::write_to_dds(const void* raw) {
  published_.fetch_add(1);
  if (!dds_write_needed()) return;
  // DataWriter::write takes void*; it only reads the sample.
  if (writer_->write(const_cast<void*>(raw))) {
    context_->dds_samples_written.fetch_add(1);
    return;
  }
  // Keep-all and reliable: every sample is owed to the readers. Fast DDS 2.9 refuses one
  // when its history is full of unacknowledged samples, at once or after max_blocking_time
  // (100 ms; 1-27 of a 10,000-message burst lost in 11 of 105 runs), so wait for
  // acknowledgments and write again, for at most kKeepAllBlockingS: back-pressure, as
  // keep-all asks.
  if (qos_.history() == History::KeepAll && qos_.reliability() == Reliability::Reliable) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(kKeepAllBlockingS);
    while (std::chrono::steady_clock::now() < give_up) {
      writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 10'000'000));
      if (writer_->write(const_cast<void*>(raw))) {
        context_->dds_samples_written.fetch_add(1);
        return;
      }
    }
  }
  // Not written: the sample is lost, said once and per 1000.
  const uint64_t failed = failed_writes_.fetch_add(1) + 1;
  if (failed == 1 || failed % 1000 == 0) {
    Logger("rtgnav.dds", context_->logging())
        .log(LogLevel::Warn, "%s on '%s': DDS write failed, %llu sample(s) lost so far (the readers do not keep up?)",
             node_.fully_qualified().c_str(), topic_name_.c_str(), static_cast<unsigned long long>(failed));
  }
}

}  // namespace rtgnav
