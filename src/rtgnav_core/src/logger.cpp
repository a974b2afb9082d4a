#include "rtgnav_core/logger.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace rtgnav {

LogLevel parse_log_level(const std::string& level) {
  std::string lower = level;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  if (lower == "debug") return LogLevel::Debug;
  if (lower == "info") return LogLevel::Info;
  if (lower == "warn" || lower == "warning") return LogLevel::Warn;
  if (lower == "error") return LogLevel::Error;
  if (lower == "fatal") return LogLevel::Fatal;
  throw std::invalid_argument("unknown log level '" + level + "' (debug, info, warn, error, fatal)");
}

const char* to_string(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "DEBUG";
    case LogLevel::Info: return "INFO";
    case LogLevel::Warn: return "WARN";
    case LogLevel::Error: return "ERROR";
    case LogLevel::Fatal: return "FATAL";
  }
  return "?";
}

void LoggingConfig::set_default_level(LogLevel level) {
  std::lock_guard<std::mutex> lock(mutex_);
  default_level_ = level;
}

void LoggingConfig::set_level(const std::string& logger_name, LogLevel level) {
  std::lock_guard<std::mutex> lock(mutex_);
  levels_[logger_name] = level;
}

LogLevel LoggingConfig::level_for(const std::string& logger_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  // "a.b.c" inherits the level of "a.b", then "a", as rcutils loggers do.
  std::string name = logger_name;
  while (true) {
    auto found = levels_.find(name);
    if (found != levels_.end()) return found->second;
    const size_t dot = name.rfind('.');
    if (dot == std::string::npos) return default_level_;
    name.resize(dot);
  }
}

void Logger::log(LogLevel level, const char* format, ...) const {
  va_list args;
  va_start(args, format);
  vlog(level, format, args);
  va_end(args);
}

void Logger::vlog(LogLevel level, const char* format, va_list args) const {
  va_list copy;
  va_copy(copy, args);
  const int length = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::vector<char> text(static_cast<size_t>(std::max(length, 0)) + 1);
  std::vsnprintf(text.data(), text.size(), format, args);
  const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count();
  // One fprintf per line: lines of concurrent loggers do not interleave.
  std::fprintf(stderr, "[%s] [%lld.%09lld] [%s]: %s\n", to_string(level),
               static_cast<long long>(now / 1000000000LL), static_cast<long long>(now % 1000000000LL),
               name_.c_str(), text.data());
}

}  // namespace rtgnav
