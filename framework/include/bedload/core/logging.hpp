// Logging: one named spdlog logger per component ("bedload.<name>"), all
// sharing the same sinks: the terminal, and run.log once a run folder exists.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "bedload/core/export.hpp"

namespace spdlog {
class logger;
}

namespace bedload {

// The logger for a component or framework part; created on first use.
BEDLOAD_API std::shared_ptr<spdlog::logger> componentLogger(const std::string& name);
// Adds a file sink (run.log) to every logger, present and future; `append` keeps what
// the file holds (a restarted run).
BEDLOAD_API void logToFile(const std::filesystem::path& file, bool append = false);
// Drops the file sink (end of a run).
BEDLOAD_API void closeLogFile();

}  // namespace bedload
