// What a scheduled node sees of the run: clock, steps, seed, threads, the
// summary of scalar results, and the output files.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <nlohmann/json.hpp>

#include "bedload/core/export.hpp"
#include "bedload/io/output_store.hpp"

namespace bedload {

// Thrown by a node that stops a long call (a bed settling, a wait for another
// run) because the run was asked to stop (SIGINT/SIGTERM): nothing of that call is kept.
class BEDLOAD_API StopRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BEDLOAD_API RunContext {
 public:
  RunContext(double time_step, std::uint64_t seed, int threads, std::filesystem::path run_directory,
             OutputStore& output)
      : time_step_(time_step), seed_(seed), threads_(threads), run_directory_(std::move(run_directory)),
        output_(output) {}

  double time() const { return time_; }
  std::int64_t step() const { return step_; }
  double timeStep() const { return time_step_; }
  // Simulated time the current call covers, and where that span ends: N
  // steps from now for an `every: N` entry, the time since the last call up
  // to the end of this step for an `every: T s` one; 0 and now at start and end.
  double nodeTimeStep() const { return node_time_step_; }
  double callEnd() const { return call_end_; }
  std::uint64_t seed() const { return seed_; }
  int threads() const { return threads_; }
  const std::filesystem::path& runDirectory() const { return run_directory_; }
  OutputStore& output() { return output_; }
  // Whether the run was asked to stop (a signal); long calls check it and throw StopRequested.
  bool stopRequested() const { return stop_signal_ != nullptr && stop_signal_->load() != 0; }
  void watchStopSignal(const std::atomic<int>* signal) { stop_signal_ = signal; }
  // The run's averaging window. A sample at `time` enters an average whose own
  // start is `average_start` when averagesOpen(time, average_start). Without a
  // node that decides when the steady state begins that is time >= average_start;
  // a node that decides it (transport_rate's start_after_transient) holds every
  // average closed, then opens them to the samples after a time, overriding
  // their own starts, so that all of them cover the same window.
  bool averagesOpen(double time, double average_start) const {
    return held_ ? time > opened_after_ : time + 1e-12 >= average_start;
  }
  void holdAverages() {
    held_ = true;
    opened_after_ = HUGE_VAL;
  }
  void openAveragesAfter(double time) { opened_after_ = time; }
  bool averagesHeld() const { return held_; }
  // Asks the run to end after the current step as completed (a node whose
  // result has reached its target error); the reason goes to the log and summary.
  void requestEnd(std::string reason) {
    if (end_reason_.empty()) end_reason_ = std::move(reason);
  }
  const std::string& endReason() const { return end_reason_; }
  // Scalar results for summary.json (SI units).
  nlohmann::json& summary() { return summary_; }
  const nlohmann::json& summary() const { return summary_; }

  void advanceTo(std::int64_t step) {
    step_ = step;
    time_ = static_cast<double>(step) * time_step_;
  }
  void setCall(double span, double end) {
    node_time_step_ = span;
    call_end_ = end;
  }

 private:
  double time_ = 0.0;
  std::int64_t step_ = 0;
  double time_step_;
  double node_time_step_ = 0.0;
  double call_end_ = 0.0;
  std::uint64_t seed_;
  int threads_;
  std::filesystem::path run_directory_;
  OutputStore& output_;
  const std::atomic<int>* stop_signal_ = nullptr;
  bool held_ = false;
  double opened_after_ = HUGE_VAL;
  std::string end_reason_;
  nlohmann::json summary_ = nlohmann::json::object();
};

}  // namespace bedload
