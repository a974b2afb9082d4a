// power_budget in isolation: fake /power/measured input, its /power/status asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "rtgnav_power/power_books.hpp"

#include "rtgnav_msgs/msg/power_forecast.hpp"
#include "rtgnav_msgs/msg/power_sample.hpp"
#include "rtgnav_msgs/msg/power_status.hpp"
#include "rtgnav_testing/component_fixture.hpp"

using namespace std::chrono_literals;
using rtgnav_msgs::msg::PowerSample;
using rtgnav_msgs::msg::PowerStatus;
using rtgnav_testing::ComponentFixture;

namespace {

constexpr const char* kComponent = "rtgnav_power::PowerBudgetComponent";

PowerSample sample(rtgnav::Time stamp, double consumed_w, double available_w) {
  PowerSample s;
  s.header().stamp(stamp.to_msg());
  s.consumed_w(consumed_w);
  s.available_w(available_w);
  return s;
}

TEST(PowerBudgetComponent, CountsAnEpisodeOverTheCapAndKeepsTheBattery) {
  ComponentFixture fixture(kComponent);
  auto& status = fixture.record<PowerStatus>("/power/status");
  // 150 W, then 230 W from 1.1 s to 2.0 s, then 150 W; a sample every 0.1 s until 3.0 s.
  rtgnav::Time last_sent;
  fixture.publish_every<PowerSample>("/power/measured", 100ms,
                                     std::function<std::optional<PowerSample>(size_t)>([&](size_t i) {
                                       if (i >= 30) return std::optional<PowerSample>();
                                       const double consumed = (i >= 10 && i < 20) ? 230.0 : 150.0;
                                       last_sent = fixture.now();
                                       return std::optional<PowerSample>(sample(last_sent, consumed, 200.0));
                                     }));
  ASSERT_TRUE(status.wait_until([](const PowerStatus& s) { return s.over_limit(); }, 2s));
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PowerStatus_Constants::STATE_OVER_LIMIT);
  EXPECT_LT(status.last()->margin_w(), 0.0);
  // The last sample leaves at 3.0 s; the status of 3.1 s has taken it.
  fixture.advance(rtgnav::Duration::from_seconds(3.15 - fixture.now().seconds()));
  const PowerStatus& last = *status.last();
  EXPECT_FALSE(last.over_limit());
  EXPECT_EQ(last.violation_count(), 1u);
  EXPECT_NEAR(last.time_over_limit_s(), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(last.peak_consumed_w(), 230.0);
  EXPECT_NEAR(last.battery_energy_wh(), 450.0 + (50.0 * 0.95 * 1.9 - 30.0) / 3600.0, 1e-9);
  EXPECT_DOUBLE_EQ(last.limit_w(), 200.0);
  EXPECT_DOUBLE_EQ(last.motion_budget_w(), 100.0);
  EXPECT_TRUE(std::isnan(last.planned_consumed_w())) << "no trajectory yet";
  EXPECT_FALSE(last.nominal_fallback());
  EXPECT_EQ(rtgnav::Time(last.consumed_stamp()), last_sent) << "consumed_w's own sample time, for the NMPC's bias";
  EXPECT_GT(rtgnav::Time(last.header().stamp()), last_sent) << "published later than the sample";
}

TEST(PowerBudgetComponent, RequestsAHoldAtTheReserveAndFallsBackWhenSamplesStop) {
  const std::string config_path = "/tmp/rtgnav_power_budget_test_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(config_path) << "power:\n  battery: {capacity_wh: 1.0, soc0: 0.25, reserve: 0.2}\n";
  ComponentFixture fixture(kComponent, {.parameters = {{"power_config_file", config_path}}});
  auto& status = fixture.record<PowerStatus>("/power/status");
  fixture.publish_every<PowerSample>("/power/measured", 100ms,
                                     std::function<std::optional<PowerSample>(size_t)>([&](size_t i) {
                                       if (i >= 30) return std::optional<PowerSample>();  // then silence
                                       return std::optional<PowerSample>(sample(fixture.now(), 236.0, 200.0));
                                     }));
  // 0.05 Wh above the reserve at 36 W lasts 5 s: the hold comes hold_lead_s (3 s) before.
  ASSERT_TRUE(status.wait_until([](const PowerStatus& s) { return s.hold_requested(); }, 3s));
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PowerStatus_Constants::STATE_RECHARGING);
  EXPECT_NEAR(fixture.now().seconds(), 2.1, 0.11);
  // Samples stop at 3 s; 1 s later the nominal cap stands in. (Before the first sample
  // the status is nominal too, which is why the stamp is part of the predicate.)
  ASSERT_TRUE(status.wait_until(
      [](const PowerStatus& s) { return s.nominal_fallback() && rtgnav::Time(s.header().stamp()).seconds() > 3.0; },
      3s));
  EXPECT_NEAR(fixture.now().seconds(), 4.1, 0.11);
  EXPECT_DOUBLE_EQ(status.last()->available_w(), 200.0);
  EXPECT_EQ(status.last()->state(), rtgnav_msgs::msg::PowerStatus_Constants::STATE_STALE);
  std::remove(config_path.c_str());
}

TEST(PowerBudgetComponent, PublishesAForecastOverItsHorizon) {
  ComponentFixture fixture(kComponent, {.parameters = {{"forecast_horizon_s", 10.0}, {"forecast_period_s", 2.0}}});
  auto& forecast = fixture.record<rtgnav_msgs::msg::PowerForecast>("/power/forecast", rtgnav::QoS(1));
  ASSERT_TRUE(forecast.wait_for(1, 1s));
  EXPECT_EQ(forecast.last()->available_w(), (std::vector<double>{200, 200, 200, 200, 200, 200}));
  EXPECT_DOUBLE_EQ(forecast.last()->period_s(), 2.0);
}

// Samples of 150 W consumed, 200 W available (charging at 50 W x 0.95) every 0.1 s, stamped
// `offset_s` after the fixture's clock, `count` of them.
void charge(ComponentFixture& fixture, double offset_s, size_t count) {
  fixture.publish_every<PowerSample>("/power/measured", 100ms,
                                     std::function<std::optional<PowerSample>(size_t)>([&fixture, offset_s, count](size_t i) {
                                       if (i >= count) return std::optional<PowerSample>();
                                       return std::optional<PowerSample>(sample(
                                           fixture.now() + rtgnav::Duration::from_seconds(offset_s), 150.0, 200.0));
                                     }));
}

std::string books_path(const std::string& name) {
  return "/tmp/rtgnav_books_component_" + std::to_string(getpid()) + "_" + name + ".yaml";
}

TEST(PowerBudgetComponent, ARestartGoesOnFromTheBooksItSaved) {
  const std::string books = books_path("resume");
  std::remove(books.c_str());
  double books_time_s = 0, books_consumed_wh = 0;
  {
    ComponentFixture first(kComponent, {.parameters = {{"books_file", books}}});
    charge(first, 0.0, 20);  // 20 samples, 1.9 s apart first to last
    first.advance(rtgnav::Duration::from_seconds(2.5));
  }  // destroyed: the books saved on exit too
  const rtgnav::power::PowerBooks saved = rtgnav::power::load_power_books(books);
  books_time_s = saved.time_s;
  books_consumed_wh = saved.energy_consumed_wh;
  const double first_sample_s = books_time_s - 1.9;
  EXPECT_NEAR(first_sample_s, 0.0, 0.15) << "the first sample goes out at the fixture's start";
  EXPECT_NEAR(saved.battery_energy_wh, 450.0 + 50.0 * 0.95 * 1.9 / 3600.0, 1e-9);

  // Started again: its samples stamped from 5 s on (its own clock starts at 0 again).
  ComponentFixture second(kComponent, {.parameters = {{"books_file", books}}});
  auto& status = second.record<PowerStatus>("/power/status");
  charge(second, 5.0, 10);
  ASSERT_TRUE(status.wait_until([&](const PowerStatus& s) { return s.energy_consumed_wh() > books_consumed_wh; }, 2s));
  second.advance(rtgnav::Duration::from_seconds(1.5));
  // The books' last sample (150 W / 200 W) held over the restart's gap, then the new ones:
  // charging at 50 W x 0.95 from the first run's first sample to the new last one, as if no
  // restart came between.
  const double charged_s = rtgnav::Time(status.last()->consumed_stamp()).seconds() - first_sample_s;
  EXPECT_GT(charged_s, 5.0);
  EXPECT_NEAR(status.last()->battery_energy_wh(), 450.0 + 50.0 * 0.95 * charged_s / 3600.0, 1e-9);
  EXPECT_NEAR(status.last()->energy_consumed_wh(), 150.0 * charged_s / 3600.0, 1e-9);
  std::remove(books.c_str());
}

TEST(PowerBudgetComponent, BooksOfAnotherRunOrUnreadableAreNotResumed) {
  const std::string books = books_path("other_run");
  rtgnav::power::PowerBooks later;
  later.time_s = 100.0;  // after this run's samples: another run's (simulated time started again)
  later.battery_energy_wh = 123.0;
  rtgnav::power::save_power_books(books, later);
  {
    ComponentFixture fixture(kComponent, {.parameters = {{"books_file", books}}});
    auto& status = fixture.record<PowerStatus>("/power/status");
    charge(fixture, 0.0, 5);
    ASSERT_TRUE(status.wait_until([](const PowerStatus& s) { return s.energy_consumed_wh() > 0; }, 2s));
    EXPECT_NEAR(status.last()->battery_energy_wh(), 450.0, 0.1) << "soc0's 90 % of 500 Wh, not the books' 123 Wh";
  }
  std::ofstream(books) << "time_s: [not, a, number]\n";
  {
    ComponentFixture fixture(kComponent, {.parameters = {{"books_file", books}}});
    auto& status = fixture.record<PowerStatus>("/power/status");
    charge(fixture, 0.0, 5);
    ASSERT_TRUE(status.wait_until([](const PowerStatus& s) { return s.energy_consumed_wh() > 0; }, 2s));
    EXPECT_NEAR(status.last()->battery_energy_wh(), 450.0, 0.1);
  }
  EXPECT_TRUE(std::filesystem::exists(books + ".unreadable")) << "kept for a look";
  EXPECT_TRUE(std::filesystem::exists(books)) << "written anew from this run's books";
  std::remove(books.c_str());
  std::remove((books + ".unreadable").c_str());
}

}  // namespace
