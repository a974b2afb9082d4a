#include "rtgnav_core/subscription.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "dds_guid.hpp"
#include "dds_qos.hpp"

namespace fdds = eprosima::fastdds::dds;

namespace rtgnav {

// Runs on a Fast DDS thread: only flags the subscription and wakes its executor; the
// callback itself runs on the executor.
struct SubscriptionBase::ReaderListener : fdds::DataReaderListener {
  explicit ReaderListener(SubscriptionBase& owner) : owner(owner) {}
  void on_data_available(fdds::DataReader*) override {
    owner.dds_data_.store(true);
    owner.waker_->wake();
  }
  void on_requested_incompatible_qos(fdds::DataReader*,
                                     const fdds::RequestedIncompatibleQosStatus&) override {
    owner.incompatible_qos_.fetch_add(1);
  }
  SubscriptionBase& owner;
};

SubscriptionBase::SubscriptionBase(std::shared_ptr<Context> context, const NodeName& node,
                                   const std::string& topic_name, const std::string& dds_type_name,
                                   fdds::Topic* topic, const QoS& qos, bool use_intra_process,
                                   std::shared_ptr<Waker> waker)
    : context_(std::move(context)), node_(node), topic_name_(topic_name), type_name_(dds_type_name),
      ros_type_name_(ros_type_from_dds(dds_type_name)),
      topic_(topic), qos_(qos), use_intra_process_(use_intra_process), waker_(std::move(waker)) {}

void SubscriptionBase::start() {
  if (use_intra_process_) {
    intra_process_id_ = context_->intra_process().add_subscription(
        topic_name_, type_name_, qos_,
        [this](const std::shared_ptr<const void>& message) { deliver_intra_process(message); });
  }
  if (context_->dds_enabled()) {
    listener_ = std::make_unique<ReaderListener>(*this);
    reader_ = context_->dds_subscriber()->create_datareader(
        topic_, to_reader_qos(qos_), listener_.get(),
        fdds::StatusMask::data_available() << fdds::StatusMask::requested_incompatible_qos());
    if (reader_ == nullptr) {
      throw ContextError("cannot create a DDS reader for '" + topic_name_ + "' with QoS " + qos_.to_string() +
                         context_->permission_hint("subscribe to"));
    }
    gid_ = to_gid(reader_->guid());
  }
  if (!context_->dds_enabled()) gid_ = context_->graph().make_synthetic_gid();
  EndpointInfo endpoint;
  endpoint.gid = gid_;
  endpoint.is_publisher = false;
  endpoint.topic_name = topic_name_;
  endpoint.type_name = ros_type_name_;
  endpoint.reliability = qos_.reliability() == Reliability::Reliable ? "reliable" : "best_effort";
  endpoint.durability = qos_.durability() == Durability::TransientLocal ? "transient_local" : "volatile";
  endpoint.local = true;
  context_->graph().add_endpoint(node_, endpoint);
}

SubscriptionBase::~SubscriptionBase() {
  context_->graph().remove_endpoint(node_, gid_);
  if (use_intra_process_) context_->intra_process().remove_subscription(intra_process_id_);
  if (reader_ != nullptr) {
    reader_->set_listener(nullptr);
    context_->dds_subscriber()->delete_datareader(reader_);
  }
}

void SubscriptionBase::deliver_intra_process(const std::shared_ptr<const void>& message) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    intra_queue_.push_back(message);
    // Keep last N, as the DDS reader's history would.
    if (qos_.history() != History::KeepAll) {
      while (intra_queue_.size() > std::max<size_t>(qos_.depth(), 1)) {
        intra_queue_.pop_front();
        intra_dropped_.fetch_add(1);
      }
    }
  }
  waker_->wake();
}

bool SubscriptionBase::is_ready() {
  if (dds_data_.load()) return true;
  std::lock_guard<std::mutex> lock(queue_mutex_);
  return !intra_queue_.empty();
}

// One message per call, as rclcpp takes them: a subscription that is always fed (a flood)
// must not keep the thread from the node's other subscriptions and timers (draining the
// queue, perception's cloud callback never returned during a 50 Hz flood and its odometry
// and map timer waited behind it).
void SubscriptionBase::execute() {
  std::shared_ptr<const void> intra_message;
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    if (!intra_queue_.empty()) {
      intra_message = std::move(intra_queue_.front());
      intra_queue_.pop_front();
    }
  }
  if (intra_message) {
    intra_count_.fetch_add(1);
    dispatch(intra_message);
    return;
  }
  if (reader_ == nullptr || !dds_data_.exchange(false)) return;
  // Cleared before taking: a sample arriving meanwhile sets the flag again.
  while (true) {
    std::shared_ptr<void> message = make_message();
    fdds::SampleInfo info;
    if (reader_->take_next_sample(message.get(), &info) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return;
    }
    if (!info.valid_data) continue;
    const Gid writer = to_gid(info.sample_identity.writer_guid());
    if (use_intra_process_ && context_->is_intra_process_writer(writer)) {
      continue;  // already delivered intra-process
    }
    count_dropped_before(writer, info.sample_identity.sequence_number().to64long());
    dds_count_.fetch_add(1);
    dds_data_.store(true);  // more may wait in the reader: the next call takes them, or finds none
    dispatch(message);
    return;
  }
}

void SubscriptionBase::count_dropped_before(const Gid& writer, int64_t sequence) {
  const auto [last, first] = last_sequence_.try_emplace(writer, sequence);
  if (first) return;  // what it wrote before this reader matched is not ours to count
  if (sequence > last->second + 1) dds_dropped_.fetch_add(uint64_t(sequence - last->second - 1));
  last->second = std::max(last->second, sequence);
}

size_t SubscriptionBase::get_publisher_count() const {
  size_t count = use_intra_process_
                     ? context_->intra_process().matching_publisher_count(topic_name_, type_name_, qos_)
                     : 0;
  if (reader_ != nullptr) {
    fdds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    count += static_cast<size_t>(status.current_count);
    // Local intra-process writers are matched over DDS too: do not count them twice.
    if (use_intra_process_) {
      std::vector<eprosima::fastrtps::rtps::InstanceHandle_t> publications;
      reader_->get_matched_publications(publications);
      for (const auto& handle : publications) {
        if (context_->is_intra_process_writer(to_gid(handle))) --count;
      }
    }
  }
  return count;
}

}  // namespace rtgnav
