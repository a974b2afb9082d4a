// The test kit tested on itself and on the framework's demo components.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "delayed_echo.hpp"
#include "rtgnav_testing/component_fixture.hpp"

using namespace std::chrono_literals;
using rtgnav_testing::ComponentFixture;
using rtgnav_testing::FixtureOptions;
using String = std_msgs::msg::String;

RTGNAV_REGISTER_COMPONENT(rtgnav_testing_demo::DelayedEcho)

namespace {

String text(const std::string& data) {
  String message;
  message.data(data);
  return message;
}

std::vector<std::string> data_of(const std::vector<std::shared_ptr<const String>>& messages) {
  std::vector<std::string> data;
  for (const auto& m : messages) data.push_back(m->data());
  return data;
}

TEST(ComponentFixture, DelayedEchoOnScriptedInputAndAdvancedClock) {
  ComponentFixture fixture("rtgnav_testing_demo::DelayedEcho", {.parameters = {{"delay_s", 0.25}}});
  auto& out = fixture.record<String>("out");
  fixture.publish_every<String>("in", 100ms, {text("a"), text("b"), text("c")});

  fixture.advance(300ms);  // inputs at 0.1, 0.2, 0.3 s; the first echo is due at 0.35 s
  EXPECT_EQ(out.count(), 0u);
  ASSERT_TRUE(out.wait_for(3, 1s));
  EXPECT_EQ(data_of(out.all()), (std::vector<std::string>{"a", "b", "c"}));
  const std::vector<int64_t> expected_ns = {350000000, 450000000, 550000000};
  std::vector<int64_t> times_ns;
  for (const auto& t : out.times()) times_ns.push_back(t.nanoseconds());
  EXPECT_EQ(times_ns, expected_ns);
  EXPECT_EQ(fixture.now().nanoseconds(), 550000000) << "the clock stops when the wait is satisfied";
  EXPECT_EQ(fixture.received_by_component("in"), 3u);
  EXPECT_EQ(fixture.published_by_component("out"), 3u);
}

TEST(ComponentFixture, ByTypeWithRemapsAndPredicates) {
  auto fixture = ComponentFixture::of_type<rtgnav_testing_demo::DelayedEcho>(
      {.parameters = {{"delay_s", 0.5}}, .arguments = {"-r", "out:=/echoed"}});
  auto& out = fixture->record<String>("/echoed");
  size_t index = 0;
  fixture->publish_every<String>("in", 1s, std::function<std::optional<String>(size_t)>([&](size_t i) {
    index = i;
    return i < 5 ? std::optional<String>(text("n" + std::to_string(i))) : std::nullopt;
  }));
  ASSERT_TRUE(out.wait_until([](const String& m) { return m.data() == "n3"; }, 10s));
  EXPECT_EQ(out.last()->data(), "n3");
  EXPECT_EQ(fixture->now().nanoseconds(), 4500000000) << "n3 leaves at 4 s + 0.5 s";
  EXPECT_EQ(fixture->component_as<rtgnav_testing_demo::DelayedEcho>().get_name(), "delayed_echo");
}

TEST(ComponentFixture, RecorderReportsQosMismatchInsteadOfTimingOut) {
  ComponentFixture fixture("rtgnav_testing_demo::DelayedEcho", {.parameters = {{"best_effort_output", true}}});
  auto& out = fixture.record<String>("out");  // reliable: cannot match a best-effort publisher
  fixture.publish("in", text("lost"));
  const auto result = out.wait_for(1, 1s);
  EXPECT_FALSE(result);
  const std::string message = result.message();
  EXPECT_NE(message.find("QoS mismatch: the subscription requests reliable delivery, the publisher offers "
                         "best effort"), std::string::npos) << message;
  EXPECT_FALSE(out.qos_mismatch().empty());

  auto& sensor = fixture.record<String>("out", rtgnav::SensorDataQoS());  // best effort matches
  EXPECT_TRUE(sensor.qos_mismatch().empty());
  fixture.publish("in", text("heard"));
  ASSERT_TRUE(sensor.wait_for(1, 1s));
  EXPECT_EQ(sensor.last()->data(), "heard");
}

TEST(ComponentFixture, InputTheComponentCannotHearFailsTheTest) {
  ComponentFixture fixture("rtgnav_testing_demo::DelayedEcho");
  EXPECT_NONFATAL_FAILURE(fixture.publish("in", text("x"), rtgnav::SensorDataQoS()),
                          "QoS mismatch: the component will not hear the test's input on /in");
}

TEST(ComponentFixture, TimeoutListsTheComponentsTopicsTypesAndCounts) {
  ComponentFixture fixture("rtgnav_testing_demo::DelayedEcho", {.parameters = {{"delay_s", 5.0}}});
  auto& out = fixture.record<String>("out");
  fixture.publish("in", text("slow"));
  const auto result = out.wait_for(1, 2s);
  ASSERT_FALSE(result);
  const std::string message = result.message();
  for (const char* expected :
       {"waited 2 s for 1 message(s) on /out, got 0", "component /delayed_echo (rtgnav_testing_demo::DelayedEcho)",
        "/out  std_msgs/msg/String  [reliable, volatile, keep_last(10)]  0 published, 0 recorded",
        "/in  std_msgs/msg/String  [reliable, volatile, keep_last(10)]  1 received, 1 fed by the test"}) {
    EXPECT_NE(message.find(expected), std::string::npos) << "missing: " << expected << "\nin:\n" << message;
  }
}

TEST(ComponentFixture, TwoFixturesInOneBinaryStayIsolated) {
  for (bool use_dds : {false, true}) {
    ComponentFixture first("rtgnav_testing_demo::DelayedEcho", {.use_dds = use_dds});
    ComponentFixture second("rtgnav_testing_demo::DelayedEcho", {.use_dds = use_dds});
    if (use_dds) {
      EXPECT_NE(first.context()->domain_id(), second.context()->domain_id());
    }
    auto& first_out = first.record<String>("out");
    auto& second_out = second.record<String>("out");
    first.publish("in", text("only first"));
    ASSERT_TRUE(first_out.wait_for(1, 1s)) << "use_dds=" << use_dds;
    second.advance(1s);
    EXPECT_EQ(second_out.count(), 0u) << "use_dds=" << use_dds;
    EXPECT_EQ(second.received_by_component("in"), 0u) << "use_dds=" << use_dds;
  }
}

// The framework's own demo components, tested with the kit.
TEST(DemoComponents, TalkerPublishesOncePerPeriod) {
  ComponentFixture fixture("rtgnav_demo::Talker", {.parameters = {{"period_s", 0.5}}});
  auto& chatter = fixture.record<String>("chatter");
  ASSERT_TRUE(chatter.wait_for(3, 2s));
  EXPECT_EQ(data_of(chatter.all()), (std::vector<std::string>{"Hello World: 1", "Hello World: 2", "Hello World: 3"}));
  EXPECT_EQ(chatter.times().back().nanoseconds(), 1500000000);
}

TEST(DemoComponents, ListenerTakesEveryMessage) {
  ComponentFixture fixture("rtgnav_demo::Listener", {.arguments = {"-r", "chatter:=/news"}});
  fixture.publish_every<String>("/news", 10ms, {text("one"), text("two"), text("three")});
  ASSERT_TRUE(fixture.spin_until([&] { return fixture.received_by_component("/news") == 3; }, 1s))
      << fixture.describe();
  EXPECT_EQ(fixture.received_by_component("chatter"), 3u) << "resolved through the remap";
}

TEST(DemoComponents, TalkerOverDdsOnItsOwnDomain) {
  ComponentFixture fixture("rtgnav_demo::Talker", {.parameters = {{"period_s", 0.1}}, .use_sim_time = false,
                                                   .use_dds = true});
  auto& chatter = fixture.record<String>("chatter");
  ASSERT_TRUE(chatter.wait_for(2, 5s));
  EXPECT_EQ(chatter.all().front()->data(), "Hello World: 1");
}

}  // namespace
