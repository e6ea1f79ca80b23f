// The process side of `bedload campaign`: each case runs as a child process
// (`bedload run ... --resume`) with its output in a log file, up to a number of
// slots at once. Which case a free slot takes comes from a CaseSource: the
// pending cases in order on one machine, or, under MPI, the coordinator on
// rank 0 handing cases out as ranks ask for them (campaign_mpi.hpp), so a rank
// that finishes a short case takes the next one while others run long ones.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace bedload::app {

// SIGINT/SIGTERM received by the campaign (0: none); the handlers set it.
int campaignStopSignal();
void installCampaignStopHandlers();

class CaseSource {
 public:
  virtual ~CaseSource() = default;
  // The case a free slot runs next, or nothing when none is left for this process.
  virtual std::optional<std::size_t> next() = 0;
  // A case this process ran has ended; `outcome` is "completed", "interrupted" or "failed: ...".
  virtual void finished(std::size_t index, const std::string& outcome) = 0;
  // Called between waits (rank 0 answers the other ranks here).
  virtual void serve() {}
  // This process runs no more cases (a worker tells rank 0).
  virtual void close() {}
  // False while other processes may still ask for cases or report them.
  virtual bool othersDone() const { return true; }
};

// The pending cases in order, for a campaign on one machine.
class LocalCaseSource : public CaseSource {
 public:
  using Report = std::function<void(std::size_t index, const std::string& outcome)>;
  LocalCaseSource(std::vector<std::size_t> pending, Report started, Report finished);
  std::optional<std::size_t> next() override;
  void finished(std::size_t index, const std::string& outcome) override;

 private:
  std::vector<std::size_t> pending_;
  std::size_t next_ = 0;
  Report on_started_, on_finished_;
};

// How to start a case (its pid) and what came of it (from its exit status).
struct CaseLauncher {
  std::function<pid_t(std::size_t index)> start;
  std::function<std::string(std::size_t index, int wait_status)> outcome;
};

// Runs cases from `source` in up to `slots` child processes until the source
// has none left and every child has ended. On SIGINT/SIGTERM it takes no new
// case and passes the signal to the running ones, which checkpoint and stop.
void runCases(CaseSource& source, const CaseLauncher& launcher, int slots);

// The last non-empty line of a case's log (the reason a failed run gives).
std::string lastLine(const std::filesystem::path& file);

// What came of a run in `folder`, from its exit status and summary:
// "completed", "interrupted" or "failed: exit N: <last line of log>".
std::string runOutcome(const std::filesystem::path& folder, const std::filesystem::path& log, int wait_status);

// This program (/proc/self/exe): cases run the same build as the campaign.
std::filesystem::path bedloadProgram();

// Starts `program ARGUMENTS` with stdout and stderr in `log`; the child is sent
// SIGTERM if this process dies, so no case outlives a killed campaign.
pid_t launchProcess(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                    const std::filesystem::path& log);

}  // namespace bedload::app
