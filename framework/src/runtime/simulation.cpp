#include "bedload/runtime/simulation.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>

#include "bedload/core/logging.hpp"
#include "bedload/runtime/run_context.hpp"
#include "bedload/version.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace bedload {

namespace {

std::atomic<int> g_stop_signal{0};

extern "C" void requestStop(int signal) { g_stop_signal = signal; }

class SignalGuard {
 public:
  SignalGuard() {
    g_stop_signal = 0;
    previous_int_ = std::signal(SIGINT, requestStop);
    previous_term_ = std::signal(SIGTERM, requestStop);
  }
  ~SignalGuard() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Progress as a live line on a terminal, as periodic log lines otherwise.
class Progress {
 public:
  Progress(std::int64_t total_steps, double end_time)
      : total_steps_(total_steps), end_time_(end_time), terminal_(isatty(STDERR_FILENO) != 0),
        log_(componentLogger("bedload.run")), start_(Clock::now()), last_(start_) {}

  void update(std::int64_t step, double time) {
    if ((step & 255) != 0) return;
    const double since_last = std::chrono::duration<double>(Clock::now() - last_).count();
    if (since_last < (terminal_ ? 0.5 : 30.0)) return;
    last_ = Clock::now();
    const double elapsed = secondsSince(start_);
    const double rate = static_cast<double>(step) / std::max(elapsed, 1e-9);
    const double remaining = static_cast<double>(total_steps_ - step) / std::max(rate, 1e-9);
    if (terminal_)
      fmt::print(stderr, "\r  t = {:.4g} / {:.4g} s   {:.0f} steps/s   {:.0f} s left   ", time, end_time_, rate, remaining);
    else
      log_->info("t = {:.4g} / {:.4g} s, {:.0f} steps/s, {:.0f} s left", time, end_time_, rate, remaining);
  }

  void finish() const {
    if (terminal_ && secondsSince(start_) >= 0.5) fmt::print(stderr, "\n");
  }

 private:
  std::int64_t total_steps_;
  double end_time_;
  bool terminal_;
  std::shared_ptr<spdlog::logger> log_;
  Clock::time_point start_, last_;
};

struct ScheduledNode {
  Node* node;
  std::int64_t every;
};

Node* asNode(const Workflow& workflow, const std::string& name) {
  return dynamic_cast<Node*>(workflow.find(name)->object.get());
}

std::vector<ScheduledNode> nodesAt(const Workflow& workflow, ScheduleEntry::When when) {
  std::vector<ScheduledNode> nodes;
  for (const auto& entry : workflow.schedule)
    if (entry.when == when)
      for (const auto& name : entry.run) nodes.push_back({asNode(workflow, name), entry.every});
  return nodes;
}

void writeMeta(OutputStore& output, const Workflow& workflow, const RunContext& context) {
  output.writeString("/meta/workflow", workflow.resolved().dump(2));
  output.writeString("/meta/version", kVersion);
  output.writeString("/meta/git_revision", kGitRevision);
  output.writeInt("/meta/seed", static_cast<std::int64_t>(context.seed()));
  output.writeInt("/meta/threads", context.threads());
  output.flush();
}

void writeJsonAtomically(const std::filesystem::path& file, const nlohmann::json& value) {
  const auto temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << value.dump(2) << '\n';
  }
  std::filesystem::rename(temporary, file);
}

std::size_t particleCount(const Workflow& workflow) {
  std::size_t count = 0;
  for (const auto& instance : workflow.components)
    if (const auto* node = dynamic_cast<const Node*>(instance.object.get())) count += node->particleCount();
  return count;
}

const char* statusName(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Failed: return "failed";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "?";
}

class Runner {
 public:
  Runner(Workflow& workflow, const RunOptions& options)
      : workflow_(workflow), options_(options), output_(options.out_dir / "profiles.h5"),
        context_(workflow.run.time_step, workflow.run.seed, options.threads, options.out_dir, output_),
        log_(componentLogger("bedload.run")) {}

  RunResult run() {
    const double end_time = options_.until.value_or(workflow_.run.end_time);
    const std::int64_t total_steps = stepCount(end_time, workflow_.run.time_step);
    log_->info("workflow '{}': {} steps of {:.4g} s to t = {:.4g} s ({}), seed {}, {} thread(s)", workflow_.name,
               total_steps, workflow_.run.time_step, end_time, workflow_.run.time_step_reason, workflow_.run.seed,
               options_.threads);
    writeMeta(output_, workflow_, context_);
    RunResult result;
    const auto start = Clock::now();
    try {
      stepThrough(total_steps, end_time);
      if (g_stop_signal != 0) {
        result.status = RunStatus::Interrupted;
        result.message = "interrupted by signal " + std::to_string(g_stop_signal.load()) + " at step " +
                         std::to_string(context_.step()) + ", t = " + std::to_string(context_.time()) + " s";
      }
    } catch (const SimulationError& e) {
      result.status = RunStatus::Failed;
      result.message = e.what();
    }
    finalizeAll(result);
    result.summary = summary(result, secondsSince(start));
    writeJsonAtomically(options_.out_dir / "summary.json", result.summary);
    output_.flush();
    return result;
  }

 private:
  void stepThrough(std::int64_t total_steps, double end_time) {
    for (const auto& name : workflow_.nodesInGraphOrder()) asNode(workflow_, name)->initialize(context_);
    runOnce(nodesAt(workflow_, ScheduleEntry::When::Start));
    const auto every = nodesAt(workflow_, ScheduleEntry::When::Every);
    Progress progress(total_steps, end_time);
    const auto loop_start = Clock::now();
    std::int64_t step = 0;
    for (; step < total_steps && g_stop_signal == 0; ++step) {
      context_.advanceTo(step);
      for (const auto& scheduled : every) {
        if (step % scheduled.every != 0) continue;
        context_.setNodeTimeStep(static_cast<double>(scheduled.every) * workflow_.run.time_step);
        scheduled.node->execute(context_);
      }
      progress.update(step, context_.time());
    }
    progress.finish();
    stepping_seconds_ = secondsSince(loop_start);
    context_.advanceTo(step);
    steps_done_ = step;
    if (g_stop_signal == 0) runOnce(nodesAt(workflow_, ScheduleEntry::When::End));
  }

  // `at: start` and `at: end` entries: one call, covering no simulated time.
  void runOnce(const std::vector<ScheduledNode>& nodes) {
    context_.setNodeTimeStep(0.0);
    for (const auto& scheduled : nodes) scheduled.node->execute(context_);
  }

  // Every node finalises, even after a failure, so that its outputs are complete.
  void finalizeAll(RunResult& result) {
    for (const auto& name : workflow_.nodesInGraphOrder()) {
      try {
        asNode(workflow_, name)->finalize(context_);
      } catch (const std::exception& e) {
        log_->error("finalising '{}' failed: {}", name, e.what());
        if (result.status == RunStatus::Completed) {
          result.status = RunStatus::Failed;
          result.message = e.what();
        }
      }
    }
  }

  nlohmann::json summary(const RunResult& result, double wall_seconds) const {
    nlohmann::json summary = context_.summary();
    const std::size_t particles = particleCount(workflow_);
    summary["workflow"] = workflow_.name;
    summary["version"] = kVersion;
    summary["git_revision"] = kGitRevision;
    summary["seed"] = workflow_.run.seed;
    summary["threads"] = options_.threads;
    summary["wall_seconds"] = wall_seconds;
    summary["simulated_time"] = context_.time();
    summary["time_step"] = workflow_.run.time_step;
    summary["steps"] = steps_done_;
    summary["n_particles"] = particles;
    summary["stepping_seconds"] = stepping_seconds_;  // the time loop alone, without set-up and finalising
    summary["particle_steps_per_second"] =
        static_cast<double>(particles) * static_cast<double>(steps_done_) / std::max(stepping_seconds_, 1e-9);
    summary["status"] = statusName(result.status);
    if (!result.message.empty()) summary["message"] = result.message;
    return summary;
  }

  Workflow& workflow_;
  const RunOptions& options_;
  OutputStore output_;
  RunContext context_;
  std::shared_ptr<spdlog::logger> log_;
  std::int64_t steps_done_ = 0;
  double stepping_seconds_ = 0.0;
};

}  // namespace

std::int64_t stepCount(double end_time, double time_step) {
  return static_cast<std::int64_t>(std::ceil(end_time / time_step - 1e-9));
}

RunResult runWorkflow(Workflow& workflow, const RunOptions& options) {
  std::filesystem::create_directories(options.out_dir);
  logToFile(options.out_dir / "run.log");
#ifdef _OPENMP
  omp_set_num_threads(options.threads);
#endif
  writeJsonAtomically(options.out_dir / "resolved_workflow.json", workflow.resolved());
  SignalGuard signals;
  RunResult result = Runner(workflow, options).run();
  closeLogFile();
  return result;
}

}  // namespace bedload
