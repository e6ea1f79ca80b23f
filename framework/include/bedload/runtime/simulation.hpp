// Runs a validated workflow: initialises the nodes in graph order, steps the
// schedule with sub-cycling, finalises, and writes the run folder
// (summary.json, profiles.h5, resolved_workflow.json, run.log). Outputs are
// written also when the run fails or is interrupted.
//
// Checkpoints (bedload/io/checkpoint.hpp): checkpoint.h5 in the run folder
// every `checkpoint_every` simulated seconds and whenever the time loop ends
// (end time, --until, SIGINT/SIGTERM); when the run fails, the state at the
// failure goes to checkpoint_failed.h5, marked failed, and checkpoint.h5
// stays the last good one. A restart initialises the nodes as usual, restores
// every node's state and port data, and continues at the checkpoint's step:
// bit-identical to the uninterrupted run for the same build and thread count.
//
// A branch starts a new run folder from a checkpoint's state: the same
// workflow (components, graph, schedule, physics, seed) except the time step,
// what sets it and when the averages start. Simulated time goes on from the
// checkpoint's, at the step nearest to it on the new step's grid (at most
// half a step off), so one spun-up bed serves several time steps or
// averaging windows without a spin-up of its own each.
#pragma once

#include <filesystem>
#include <optional>

#include "bedload/core/export.hpp"
#include "bedload/io/checkpoint.hpp"
#include "bedload/workflow/workflow.hpp"

namespace bedload {

struct BEDLOAD_API RunOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  std::optional<double> until;  // overrides run.end_time
  std::optional<double> checkpoint_every;  // simulated seconds between checkpoints
  std::filesystem::path restart;  // checkpoint file to continue from (empty: a new run)
  std::filesystem::path branch_from;  // checkpoint file whose state a new run starts from (empty: none)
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

// The reason the workflow cannot continue from `checkpoint` with `options`
// (another workflow, a failed checkpoint, another run folder), or "" when it can.
BEDLOAD_API std::string restartProblem(const Workflow& workflow, const CheckpointFile& checkpoint,
                                       const RunOptions& options);

// The reason the workflow cannot branch from `checkpoint` into options.out_dir
// (a failed checkpoint, another workflow than the step and averaging start
// allow, the checkpoint's own folder, a time at or past the end), or "".
BEDLOAD_API std::string branchProblem(const Workflow& workflow, const CheckpointFile& checkpoint,
                                      const RunOptions& options);

// True when simulated time `time` is at or past the run's end (--until or the workflow's end time).
BEDLOAD_API bool reachesEnd(double time, const Workflow& workflow, const RunOptions& options);

// Number of base steps to reach `end_time` with `time_step`.
// The most steps a run may take: the step counts stay far inside 64 bits.
inline constexpr double kMostSteps = 1.0e15;
// Throws std::overflow_error (stepCountProblem's message) beyond kMostSteps.
BEDLOAD_API std::int64_t stepCount(double end_time, double time_step);
// Why a run to `end_time` at `time_step` would take too many steps; "" when it would not.
BEDLOAD_API std::string stepCountProblem(double end_time, double time_step);

// Writes `value` to `file` through a temporary file and a rename, so a reader never sees half a file.
BEDLOAD_API void writeJsonAtomically(const std::filesystem::path& file, const nlohmann::json& value);

}  // namespace bedload
