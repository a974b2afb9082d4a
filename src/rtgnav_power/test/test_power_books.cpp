// The power books carried over a restart: written and read back exactly, a budget restored
// from them going on as the one that wrote them, and files that are not books refused with
// the file and the key named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "rtgnav_power/power_budget.hpp"

using namespace rtgnav::power;

namespace {

std::string temporary_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rtgnav_books_" + std::to_string(getpid()) + "_" + name)).string();
}

// A drive over the cap and down to a hold: every field of the books has moved off its default.
void drive(PowerBudget& budget, int from, int to) {
  for (int i = from; i < to; ++i) {
    const double consumed_w = i % 50 < 10 ? 260.0 : 225.0;
    budget.add_sample(0.1 * i, consumed_w, 200.0 - 0.01 * i);
  }
}

PowerConfig small_battery() {
  PowerConfig config;
  config.battery.capacity_wh = 1.0;
  config.battery.soc0 = 0.3;
  config.battery.reserve = 0.2;
  return config;
}

TEST(PowerBooks, AreWrittenAndReadBackExactly) {
  PowerBudget budget(small_battery());
  drive(budget, 1, 80);
  const PowerBooks books = *budget.books();
  EXPECT_GT(books.violation_count, 0u);
  EXPECT_TRUE(books.hold_requested) << "the drive reaches the hold";
  const std::string path = temporary_path("exact.yaml");
  save_power_books(path, books);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp")) << "renamed over the file";
  const PowerBooks read = load_power_books(path);
  EXPECT_EQ(read.time_s, books.time_s);
  EXPECT_EQ(read.battery_energy_wh, books.battery_energy_wh);
  EXPECT_EQ(read.battery_wasted_wh, books.battery_wasted_wh);
  EXPECT_EQ(read.battery_unmet_wh, books.battery_unmet_wh);
  EXPECT_EQ(read.last_consumed_w, books.last_consumed_w);
  EXPECT_EQ(read.last_available_w, books.last_available_w);
  EXPECT_EQ(read.peak_consumed_w, books.peak_consumed_w);
  EXPECT_EQ(read.energy_consumed_wh, books.energy_consumed_wh);
  EXPECT_EQ(read.energy_available_wh, books.energy_available_wh);
  EXPECT_EQ(read.time_over_limit_s, books.time_over_limit_s);
  EXPECT_EQ(read.violation_count, books.violation_count);
  EXPECT_EQ(read.over_limit, books.over_limit);
  EXPECT_EQ(read.hold_requested, books.hold_requested);
  EXPECT_EQ(read.warned_reserve, books.warned_reserve);
  std::remove(path.c_str());
}

TEST(PowerBooks, ARestoredBudgetGoesOnAsTheOneThatWroteThem) {
  PowerBudget whole(small_battery());
  drive(whole, 1, 200);
  PowerBudget first(small_battery());
  drive(first, 1, 120);
  EXPECT_FALSE(PowerBudget(small_battery()).books()) << "no books before the first sample";
  PowerBudget second(small_battery());
  second.restore(*first.books());
  drive(second, 120, 200);
  const auto expected = whole.status(20.0), got = second.status(20.0);
  EXPECT_NEAR(got.battery_energy_wh, expected.battery_energy_wh, 1e-12);  // Kahan remainder not carried
  EXPECT_DOUBLE_EQ(got.energy_consumed_wh, expected.energy_consumed_wh);
  EXPECT_DOUBLE_EQ(got.energy_available_wh, expected.energy_available_wh);
  EXPECT_DOUBLE_EQ(got.time_over_limit_s, expected.time_over_limit_s);
  EXPECT_EQ(got.violation_count, expected.violation_count);
  EXPECT_EQ(got.hold_requested, expected.hold_requested);
  EXPECT_DOUBLE_EQ(got.peak_consumed_w, expected.peak_consumed_w);
}

TEST(PowerBooks, ARestartGapIsBridgedByTheLastSample) {
  PowerBudget first(small_battery());
  first.add_sample(1.0, 150.0, 200.0);  // charging at 50 W x 0.95
  PowerBudget second(small_battery());
  second.restore(*first.books());
  second.add_sample(3.0, 150.0, 200.0);  // 2 s later, after the restart
  EXPECT_NEAR(second.status(3.0).battery_energy_wh, 0.3 + 50.0 * 0.95 * 2.0 / 3600.0, 1e-12);
}

void expect_refused(const std::string& text, const std::string& expected_in_message) {
  const std::string path = temporary_path("bad.yaml");
  {
    PowerBudget budget(small_battery());
    drive(budget, 1, 10);
    save_power_books(path, *budget.books());
  }
  std::string books_text;
  {
    std::ifstream in(path);
    books_text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // `text` replaces one line ("key: value") or, without a ':', is the whole file.
  const size_t colon = text.find(':');
  if (colon != std::string::npos) {
    const std::string key = text.substr(0, colon);
    const size_t at = books_text.find("\n" + key + ":");
    if (at == std::string::npos) {
      books_text += text + "\n";
    } else {
      books_text.replace(at + 1, books_text.find('\n', at + 1) - at - 1, text);
    }
  } else {
    books_text = text;
  }
  std::ofstream(path) << books_text;
  try {
    load_power_books(path);
    ADD_FAILURE() << "accepted: " << books_text;
  } catch (const BooksError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(expected_in_message), std::string::npos) << error.what();
  }
  std::remove(path.c_str());
}

TEST(PowerBooks, FilesThatAreNotBooksAreRefusedNamingTheFileAndKey) {
  expect_refused("battery_energy_wh: plenty", "key 'battery_energy_wh' must be a finite number");
  expect_refused("battery_energy_wh: .nan", "key 'battery_energy_wh' must be a finite number");
  expect_refused("violation_count: -1", "key 'violation_count' must be a whole number");
  expect_refused("hold_requested: maybe", "key 'hold_requested' must be true or false");
  expect_refused("soc: 0.5", "key 'soc' is not a key of the power books");
  expect_refused("time_s: [1, 2]", "key 'time_s' must be a finite number");
  expect_refused("- a list", "must be a map");
  expect_refused("time_s = 3", "must be a map");
  expect_refused("{time_s: 1", "");  // a YAML syntax error
  // A key missing: the file written, one line taken out.
  const std::string path = temporary_path("missing.yaml");
  std::ofstream(path) << "time_s: 1\n";
  try {
    load_power_books(path);
    ADD_FAILURE() << "accepted books with one key";
  } catch (const BooksError& error) {
    EXPECT_NE(std::string(error.what()).find("key 'battery_energy_wh' is missing"), std::string::npos) << error.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(load_power_books(temporary_path("absent.yaml")), BooksError);
  EXPECT_THROW(load_power_books(std::filesystem::temp_directory_path().string()), BooksError) << "a directory";
}

TEST(PowerBooks, RestoringAnEnergyOutsideTheBatteryIsRefused) {
  PowerBudget budget(small_battery());
  PowerBooks books;
  books.battery_energy_wh = 1.5;  // capacity 1 Wh
  EXPECT_THROW(budget.restore(books), std::invalid_argument);
  books.battery_energy_wh = -0.1;
  EXPECT_THROW(budget.restore(books), std::invalid_argument);
}

TEST(PowerBooks, AnUnwritablePathIsAnErrorNamingIt) {
  try {
    save_power_books("/nonexistent_directory/books.yaml", PowerBooks{});
    ADD_FAILURE() << "saved into a directory that does not exist";
  } catch (const BooksError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent_directory/books.yaml"), std::string::npos) << error.what();
  }
}

}  // namespace
