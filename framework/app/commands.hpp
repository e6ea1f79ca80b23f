// The `bedload` program's commands (docs/running.md).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bedload/core/registry.hpp"
#include "bedload/io/process_lock.hpp"
#include "bedload/workflow/workflow.hpp"

namespace bedload::app {

enum ExitCode { kSuccess = 0, kOtherError = 1, kInvalidInput = 2, kSimulationFailed = 3 };

struct RunArguments {
  std::filesystem::path workflow;
  std::vector<std::string> overrides;
  std::filesystem::path out_dir;  // empty: runs/<workflow name>/
  int threads = 1;
  std::optional<double> until;
  std::optional<double> checkpoint_every;
  std::filesystem::path restart;  // a run folder or a checkpoint file
  std::filesystem::path branch_from;  // a run folder or a checkpoint file whose state a new run starts from
  bool resume = false;  // continue the run in out_dir from its checkpoint when it can, else start afresh
  int replicas = 1;  // K > 1: K runs with seeds seed ... seed + K - 1 and their ensemble (ensemble.hpp)
  bool data_flow = false;  // check: print who reads, modifies, adds to and writes what, in schedule order
  std::optional<double> max_memory_gb;  // the scene-size guard's limit (absent: the machine's memory)
};

int runCommand(const RunArguments& arguments);
// `bedload run --replicas K` (replicas.cpp).
int replicasCommand(const RunArguments& arguments);
int checkCommand(const RunArguments& arguments);
// `markdown_dir` not empty: rewrite the parameter tables of the plugin READMEs there.
int pluginsCommand(bool as_json, const std::filesystem::path& markdown_dir);
int schemaCommand(const std::filesystem::path& out_dir);

// The workflow in `file` with `sets` (NAME=VALUE or COMPONENT.PARAM=VALUE) applied;
// throws InputError with every problem. `registry` must outlive the workflow.
Workflow loadWithSets(const std::filesystem::path& file, const std::vector<std::string>& sets, Registry& registry);

// A run folder's summary.json (null when missing or unreadable), and its status ("" without one).
nlohmann::json readRunSummary(const std::filesystem::path& run_dir);
std::string runStatus(const std::filesystem::path& run_dir);

// The lock file of a run, ensemble or campaign folder (see process_lock.hpp).
std::filesystem::path folderLockFile(const std::filesystem::path& folder);
// Takes `folder` (created if need be) for this command, which does `what`; throws
// std::runtime_error naming the live holder when another process has it.
ProcessLock lockFolder(const std::filesystem::path& folder, const std::string& what);

// Prints the results a reader looks for first, when the run has them (bedload scenes).
void printHeadline(const nlohmann::json& summary, const std::filesystem::path& out_dir);

// Runs `body`, mapping the framework's exceptions to exit codes and messages.
int guardedCommand(const std::function<int()>& body);

// Registry with the built-in types only (a workflow loads the plugins it lists).
Registry builtinRegistry();
// Registry with the built-in types and every plugin library in the search path.
Registry fullRegistry();
// JSON description of every registered type (`bedload plugins --json`).
nlohmann::json describeTypes(const Registry& registry);
// The generated schemas: file name (relative to the schema folder) -> schema.
std::vector<std::pair<std::string, nlohmann::json>> generateSchemas(const Registry& registry);

}  // namespace bedload::app
