// Loggers with levels, printing as ROS 2 does:
//   [INFO] [1700000000.123456789] [talker]: Publishing: 'Hello World: 1'
// RTGNAV_INFO(node->get_logger(), "format %d", value) mirrors RCLCPP_INFO.
#pragma once

#include <cstdarg>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace rtgnav {

enum class LogLevel { Debug = 10, Info = 20, Warn = 30, Error = 40, Fatal = 50 };
LogLevel parse_log_level(const std::string& level);  // "debug".."fatal"; throws invalid_argument
const char* to_string(LogLevel level);                // "DEBUG".."FATAL"

// Per-process logging settings: a default level and per-logger levels (--log-level).
class LoggingConfig {
 public:
  void set_default_level(LogLevel level);
  void set_level(const std::string& logger_name, LogLevel level);
  LogLevel level_for(const std::string& logger_name) const;

 private:
  mutable std::mutex mutex_;
  LogLevel default_level_ = LogLevel::Info;
  std::map<std::string, LogLevel> levels_;
};

class Logger {
 public:
  Logger(std::string name, std::shared_ptr<LoggingConfig> config)
      : name_(std::move(name)), config_(std::move(config)) {}
  const std::string& get_name() const { return name_; }
  Logger get_child(const std::string& suffix) const { return Logger(name_ + "." + suffix, config_); }
  bool enabled(LogLevel level) const { return level >= config_->level_for(name_); }
  void log(LogLevel level, const char* format, ...) const __attribute__((format(printf, 3, 4)));
  void vlog(LogLevel level, const char* format, va_list args) const;

 private:
  std::string name_;
  std::shared_ptr<LoggingConfig> config_;
};

}  // namespace rtgnav

#define RTGNAV_LOG_(logger, level, ...)                          \
  do {                                                           \
    const auto& rtgnav_logger_ = (logger);                       \
    if (rtgnav_logger_.enabled(level)) rtgnav_logger_.log(level, __VA_ARGS__); \
  } while (0)
#define RTGNAV_DEBUG(logger, ...) RTGNAV_LOG_(logger, ::rtgnav::LogLevel::Debug, __VA_ARGS__)
#define RTGNAV_INFO(logger, ...) RTGNAV_LOG_(logger, ::rtgnav::LogLevel::Info, __VA_ARGS__)
#define RTGNAV_WARN(logger, ...) RTGNAV_LOG_(logger, ::rtgnav::LogLevel::Warn, __VA_ARGS__)
#define RTGNAV_ERROR(logger, ...) RTGNAV_LOG_(logger, ::rtgnav::LogLevel::Error, __VA_ARGS__)
#define RTGNAV_FATAL(logger, ...) RTGNAV_LOG_(logger, ::rtgnav::LogLevel::Fatal, __VA_ARGS__)
