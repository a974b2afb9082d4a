// Publish-to-callback latency of rtgnav_core (Google Benchmark):
//   IntraProcess/<bytes>        publisher and subscription in one Context (shared_ptr hand-off)
//   CrossProcess/<bytes>        over DDS to an echo process and back, half the round trip
//   FastDdsCrossProcess/<bytes> the same ping-pong with bare Fast DDS on both sides: the reference
// Messages are sensor_msgs/PointCloud2 with a data blob of the given size. Every run stays
// on loopback (UDP 127.0.0.1 + shared memory). Counters: p50_us, p90_us, p99_us. With
// ROS_SECURITY_* set, the rtgnav sides run secured (the cost of DDS Security, README).
//
//   rtgnav_core_bench [--benchmark_filter=...]        (the echo side runs as a child: --echo)
#include <benchmark/benchmark.h>
#include <cstdlib>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>

#include "rtgnav_core/executor.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"

namespace fdds = eprosima::fastdds::dds;
using Cloud = sensor_msgs::msg::PointCloud2;
using Clock = std::chrono::steady_clock;

namespace {

const char* g_self = nullptr;  // argv[0], to start the echo child
// ROS_DOMAIN_ID if set (a secured run's keystore names its domain), else one of our own;
// the echo child is told the parent's.
int g_domain = std::getenv("ROS_DOMAIN_ID") ? std::atoi(std::getenv("ROS_DOMAIN_ID")) : 1 + static_cast<int>(getpid() % 200);

std::shared_ptr<Cloud> make_cloud(size_t bytes) {
  auto cloud = std::make_shared<Cloud>();
  cloud->height(1);
  cloud->width(static_cast<uint32_t>(bytes / 16));
  cloud->point_step(16);
  cloud->row_step(static_cast<uint32_t>(bytes));
  cloud->data().assign(bytes, 0x5a);
  return cloud;
}

void report(benchmark::State& state, std::vector<double>& latencies_us) {
  if (latencies_us.empty()) return;
  std::sort(latencies_us.begin(), latencies_us.end());
  auto at = [&](double q) { return latencies_us[static_cast<size_t>(q * (latencies_us.size() - 1))]; };
  state.counters["p50_us"] = at(0.5);
  state.counters["p90_us"] = at(0.9);
  state.counters["p99_us"] = at(0.99);
}

// Waits for `flag` with a deadline, spinning briefly: latency, not CPU, is measured.
bool wait_for(std::atomic<bool>& flag, std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  while (!flag.load(std::memory_order_acquire)) {
    if (Clock::now() > end) return false;
    std::this_thread::yield();
  }
  return true;
}

fdds::DomainParticipant* bare_participant() {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports = {std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(), udp};
  return factory->create_participant(g_domain, qos);
}

fdds::DataWriterQos reliable_writer_qos() {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

fdds::DataReaderQos reliable_reader_qos() {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

// --- echo side (child process) ------------------------------------------------------

int run_rtgnav_echo() {
  rtgnav::ContextOptions options;
  options.domain_id = g_domain;
  options.discovery_range = rtgnav::DiscoveryRange::Localhost;
  options.install_signal_handlers = true;
  auto context = rtgnav::Context::make(options);
  auto node = std::make_shared<rtgnav::Node>("echo", rtgnav::NodeOptions().with_context(context));
  auto pong = node->create_publisher<Cloud>("pong", rtgnav::QoS(10));
  auto ping = node->create_subscription<Cloud>(
      "ping", rtgnav::QoS(10), [&](std::shared_ptr<const Cloud> cloud) { pong->publish(cloud); });
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  executor.spin();
  return 0;
}

struct BareEcho : fdds::DataReaderListener {
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&cloud, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) writer->write(&cloud);
    }
  }
  Cloud cloud;
  fdds::DataWriter* writer = nullptr;
};

int run_fastdds_echo() {
  auto* participant = bare_participant();
  fdds::TypeSupport type(new sensor_msgs::msg::PointCloud2PubSubType());
  type.register_type(participant);
  auto* ping = participant->create_topic("rt/ping", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  auto* pong = participant->create_topic("rt/pong", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  BareEcho echo;
  echo.writer = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(pong, reliable_writer_qos());
  participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(ping, reliable_reader_qos(), &echo);
  pause();  // until SIGTERM
  return 0;
}

class EchoChild {
 public:
  explicit EchoChild(const char* kind) {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string domain = std::to_string(g_domain);
      execl(g_self, g_self, "--echo", kind, domain.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~EchoChild() {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }

 private:
  pid_t pid_;
};

// --- measuring side ------------------------------------------------------------------

void IntraProcess(benchmark::State& state) {
  rtgnav::ContextOptions options;
  options.domain_id = g_domain;
  options.discovery_range = rtgnav::DiscoveryRange::Localhost;
  auto context = rtgnav::Context::make(options);
  auto node = std::make_shared<rtgnav::Node>("bench", rtgnav::NodeOptions().with_context(context));
  std::atomic<bool> received{false};
  Clock::time_point received_at;
  auto subscription = node->create_subscription<Cloud>("cloud", rtgnav::QoS(10), [&](std::shared_ptr<const Cloud>) {
    received_at = Clock::now();
    received.store(true, std::memory_order_release);
  });
  auto publisher = node->create_publisher<Cloud>("cloud", rtgnav::QoS(10));
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  std::thread spinner([&] { executor.spin(); });
  const std::shared_ptr<const Cloud> cloud = make_cloud(static_cast<size_t>(state.range(0)));
  std::vector<double> latencies_us;
  for (auto _ : state) {
    received.store(false);
    const auto sent_at = Clock::now();
    publisher->publish(cloud);
    if (!wait_for(received, std::chrono::seconds(1))) {
      state.SkipWithError("no delivery within 1 s");
      break;
    }
    latencies_us.push_back(std::chrono::duration<double, std::micro>(received_at - sent_at).count());
  }
  executor.cancel();
  spinner.join();
  state.counters["dds_samples_written"] = static_cast<double>(context->dds_samples_written.load());
  report(state, latencies_us);
}

void CrossProcess(benchmark::State& state) {
  EchoChild child("rtgnav");
  rtgnav::ContextOptions options;
  options.domain_id = g_domain;
  options.discovery_range = rtgnav::DiscoveryRange::Localhost;
  auto context = rtgnav::Context::make(options);
  auto node = std::make_shared<rtgnav::Node>("bench", rtgnav::NodeOptions().with_context(context));
  std::atomic<bool> received{false};
  Clock::time_point received_at;
  auto pong = node->create_subscription<Cloud>("pong", rtgnav::QoS(10), [&](std::shared_ptr<const Cloud>) {
    received_at = Clock::now();
    received.store(true, std::memory_order_release);
  });
  auto ping = node->create_publisher<Cloud>("ping", rtgnav::QoS(10));
  rtgnav::SingleThreadedExecutor executor;
  executor.add_node(node);
  std::thread spinner([&] { executor.spin(); });
  const std::shared_ptr<const Cloud> cloud = make_cloud(static_cast<size_t>(state.range(0)));
  // Matched both ways before timing: one ping must come back.
  bool matched = false;
  for (int attempt = 0; attempt < 100 && !matched; ++attempt) {
    received.store(false);
    ping->publish(cloud);
    matched = wait_for(received, std::chrono::milliseconds(100));
  }
  if (!matched) state.SkipWithError("echo process not reached");
  std::vector<double> latencies_us;
  for (auto _ : state) {
    if (!matched) break;
    received.store(false);
    const auto sent_at = Clock::now();
    ping->publish(cloud);
    if (!wait_for(received, std::chrono::seconds(1))) {
      state.SkipWithError("no echo within 1 s");
      break;
    }
    latencies_us.push_back(std::chrono::duration<double, std::micro>(received_at - sent_at).count() / 2);
  }
  executor.cancel();
  spinner.join();
  report(state, latencies_us);
}

struct BareReceiver : fdds::DataReaderListener {
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&cloud, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      received_at = Clock::now();
      received.store(true, std::memory_order_release);
    }
  }
  Cloud cloud;
  std::atomic<bool> received{false};
  Clock::time_point received_at;
};

void FastDdsCrossProcess(benchmark::State& state) {
  EchoChild child("fastdds");
  auto* participant = bare_participant();
  fdds::TypeSupport type(new sensor_msgs::msg::PointCloud2PubSubType());
  type.register_type(participant);
  auto* ping_topic = participant->create_topic("rt/ping", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  auto* pong_topic = participant->create_topic("rt/pong", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  BareReceiver receiver;
  auto* writer = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(ping_topic, reliable_writer_qos());
  participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(pong_topic, reliable_reader_qos(), &receiver);
  auto cloud = make_cloud(static_cast<size_t>(state.range(0)));
  bool matched = false;
  for (int attempt = 0; attempt < 100 && !matched; ++attempt) {
    receiver.received.store(false);
    writer->write(cloud.get());
    matched = wait_for(receiver.received, std::chrono::milliseconds(100));
  }
  if (!matched) state.SkipWithError("echo process not reached");
  std::vector<double> latencies_us;
  for (auto _ : state) {
    if (!matched) break;
    receiver.received.store(false);
    const auto sent_at = Clock::now();
    writer->write(cloud.get());
    if (!wait_for(receiver.received, std::chrono::seconds(1))) {
      state.SkipWithError("no echo within 1 s");
      break;
    }
    latencies_us.push_back(std::chrono::duration<double, std::micro>(receiver.received_at - sent_at).count() / 2);
  }
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  report(state, latencies_us);
}

}  // namespace

BENCHMARK(IntraProcess)->Arg(1024)->Arg(2 * 1024 * 1024)->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(CrossProcess)->Arg(1024)->Iterations(2000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(FastDdsCrossProcess)->Arg(1024)->Iterations(2000)->Unit(benchmark::kMicrosecond)->UseRealTime();

int main(int argc, char** argv) {
  g_self = argv[0];
  setenv("ROS_LOCALHOST_ONLY", "1", 1);
  if (argc == 4 && std::strcmp(argv[1], "--echo") == 0) {
    g_domain = std::atoi(argv[3]);
    return std::strcmp(argv[2], "fastdds") == 0 ? run_fastdds_echo() : run_rtgnav_echo();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
