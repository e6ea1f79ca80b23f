// Runs a validated workflow: initialises the nodes in graph order, steps the
// schedule with sub-cycling, finalises, and writes the run folder
// (summary.json, profiles.h5, resolved_workflow.json, run.log). Outputs are
// written also when the run fails or is interrupted.
#pragma once

#include <filesystem>
#include <optional>

#include "bedload/core/export.hpp"
#include "bedload/workflow/workflow.hpp"

namespace bedload {

struct BEDLOAD_API RunOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  std::optional<double> until;  // overrides run.end_time
};

enum class RunStatus { Completed, Failed, Interrupted };

struct BEDLOAD_API RunResult {
  RunStatus status = RunStatus::Completed;
  std::string message;
  nlohmann::json summary;
};

// Runs to the end; a SimulationError or interruption (SIGINT/SIGTERM) stops it
// with the outputs so far intact, reported in the result.
BEDLOAD_API RunResult runWorkflow(Workflow& workflow, const RunOptions& options);

// Number of base steps to reach `end_time` with `time_step`.
BEDLOAD_API std::int64_t stepCount(double end_time, double time_step);

}  // namespace bedload
