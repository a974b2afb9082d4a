#include "rtgnav_power/power_books.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "rtgnav_core/yaml_text.hpp"  // header-only, yaml-cpp alone

namespace rtgnav::power {
namespace {

// The books' keys, each with its field: one list for writing and for reading.
template <typename Books, typename Visit>
void for_each_field(Books& books, Visit&& visit) {
  visit("time_s", books.time_s);
  visit("battery_energy_wh", books.battery_energy_wh);
  visit("battery_wasted_wh", books.battery_wasted_wh);
  visit("battery_unmet_wh", books.battery_unmet_wh);
  visit("last_consumed_w", books.last_consumed_w);
  visit("last_available_w", books.last_available_w);
  visit("peak_consumed_w", books.peak_consumed_w);
  visit("energy_consumed_wh", books.energy_consumed_wh);
  visit("energy_available_wh", books.energy_available_wh);
  visit("time_over_limit_s", books.time_over_limit_s);
  visit("violation_count", books.violation_count);
  visit("over_limit", books.over_limit);
  visit("hold_requested", books.hold_requested);
  visit("warned_reserve", books.warned_reserve);
}

void write_value(std::FILE* out, double value) { std::fprintf(out, "%.17g", value); }  // exact round trip
void write_value(std::FILE* out, unsigned value) { std::fprintf(out, "%u", value); }
void write_value(std::FILE* out, bool value) { std::fprintf(out, "%s", value ? "true" : "false"); }

const char* type_name(double) { return "a finite number"; }
const char* type_name(unsigned) { return "a whole number >= 0"; }
const char* type_name(bool) { return "true or false"; }

bool read_value(const YAML::Node& node, double& out) {
  double value;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) return false;
  out = value;
  return true;
}
bool read_value(const YAML::Node& node, unsigned& out) {
  int64_t value;
  if (!YAML::convert<int64_t>::decode(node, value) || value < 0 || value > int64_t(~0u)) return false;
  out = unsigned(value);
  return true;
}
bool read_value(const YAML::Node& node, bool& out) { return YAML::convert<bool>::decode(node, out); }

// Every key of the books from `root` (a map), each of its type, and no other.
PowerBooks books_from(const YAML::Node& root, const std::string& path) {
  PowerBooks books;
  std::set<std::string> known;
  for_each_field(books, [&](const char* key, auto& value) {
    known.insert(key);
    const YAML::Node node = root[key];
    if (!node) throw BooksError(path + ": key '" + key + "' is missing");
    if (!node.IsScalar() || !read_value(node, value)) {
      throw BooksError(path + ":" + std::to_string(node.Mark().line + 1) + ": key '" + key + "' must be " +
                       type_name(value));
    }
  });
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    if (!known.count(key)) throw BooksError(path + ": key '" + key + "' is not a key of the power books");
  }
  return books;
}

}  // namespace

void save_power_books(const std::string& path, const PowerBooks& books) {
  const std::string temporary = path + ".tmp";
  std::FILE* out = std::fopen(temporary.c_str(), "w");
  if (!out) throw BooksError("cannot write the power books to " + temporary + ": " + std::strerror(errno));
  std::fprintf(out, "# power_budget's books (rtgnav): read back when it starts again\n");
  for_each_field(books, [out](const char* key, const auto& value) {
    std::fprintf(out, "%s: ", key);
    write_value(out, value);
    std::fprintf(out, "\n");
  });
  const bool written = std::fflush(out) == 0 && !std::ferror(out);
  const int saved_errno = errno;
  std::fclose(out);
  if (!written || std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(written ? errno : saved_errno);
    std::remove(temporary.c_str());
    throw BooksError("cannot write the power books to " + path + ": " + reason);
  }
}

PowerBooks load_power_books(const std::string& path) {
  YAML::Node root;
  try {
    root = load_yaml_file(path);
  } catch (const std::exception& error) {
    throw BooksError(path + ": " + error.what());
  }
  if (!root.IsMap()) throw BooksError(path + ": the power books must be a map of keys");
  try {
    return books_from(root, path);
  } catch (const YAML::Exception& error) {  // a lookup among keys that are not scalars
    throw BooksError(path + ": " + error.what());
  }
}

}  // namespace rtgnav::power
