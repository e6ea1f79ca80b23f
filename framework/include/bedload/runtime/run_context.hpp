// What a scheduled node sees of the run: clock, steps, seed, threads, the
// summary of scalar results, and the output files.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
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
  nlohmann::json summary_ = nlohmann::json::object();
};

}  // namespace bedload
