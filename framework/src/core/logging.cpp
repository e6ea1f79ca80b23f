#include "bedload/core/logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <map>
#include <mutex>

namespace bedload {

namespace {

struct LogState {
  std::mutex mutex;
  std::shared_ptr<spdlog::sinks::sink> terminal = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  std::shared_ptr<spdlog::sinks::sink> file;
  std::map<std::string, std::shared_ptr<spdlog::logger>> loggers;

  LogState() {
    terminal->set_pattern("[%^%l%$] %n: %v");
    terminal->set_level(spdlog::level::info);  // debug messages go to run.log only
  }

  void applySinks(spdlog::logger& logger) const {
    auto& sinks = logger.sinks();
    sinks.clear();
    sinks.push_back(terminal);
    if (file) sinks.push_back(file);
  }
};

LogState& state() {
  static LogState instance;
  return instance;
}

}  // namespace

std::shared_ptr<spdlog::logger> componentLogger(const std::string& name) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  auto& logger = s.loggers[name];
  if (!logger) {
    logger = std::make_shared<spdlog::logger>(name);
    s.applySinks(*logger);
    logger->set_level(spdlog::level::debug);
    logger->flush_on(spdlog::level::info);  // run.log is whole up to the last line when a run is killed
  }
  return logger;
}

void logToFile(const std::filesystem::path& file, bool append) {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  s.file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), !append);
  s.file->set_pattern("%Y-%m-%d %H:%M:%S.%e [%l] %n: %v");
  s.file->set_level(spdlog::level::debug);
  for (auto& [name, logger] : s.loggers) s.applySinks(*logger);
}

void closeLogFile() {
  auto& s = state();
  std::lock_guard lock(s.mutex);
  if (s.file) s.file->flush();
  s.file.reset();
  for (auto& [name, logger] : s.loggers) s.applySinks(*logger);
}

}  // namespace bedload
