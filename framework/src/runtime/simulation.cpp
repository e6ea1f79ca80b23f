#include "bedload/runtime/simulation.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <map>
#include <new>
#include <span>

#include "bedload/core/logging.hpp"
#include "bedload/io/checkpoint.hpp"
#include "bedload/io/disk_space.hpp"
#include "bedload/runtime/run_context.hpp"
#include "bedload/version.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace bedload {

namespace {

constexpr const char* kFreeSpaceAdvice = "free some space and continue with --resume";

std::atomic<int> g_stop_signal{0};

extern "C" void requestStop(int signal) { g_stop_signal = signal; }

// The signals that checkpoint and stop a run: ^C, kill and schedulers' time
// limits, a closed terminal or lost SSH session (SIGHUP), and the warning signal
// some schedulers send before the limit (SIGUSR1).
constexpr std::array<int, 4> kStopSignals = {SIGINT, SIGTERM, SIGHUP, SIGUSR1};

class SignalGuard {
 public:
  SignalGuard() {
    g_stop_signal = 0;
    for (std::size_t k = 0; k < kStopSignals.size(); ++k) previous_[k] = std::signal(kStopSignals[k], requestStop);
  }
  ~SignalGuard() {
    for (std::size_t k = 0; k < kStopSignals.size(); ++k) std::signal(kStopSignals[k], previous_[k]);
  }

 private:
  std::array<void (*)(int), kStopSignals.size()> previous_{};
};

using Clock = std::chrono::steady_clock;

// The largest resident memory of this process so far (bytes).
std::int64_t peakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::int64_t>(usage.ru_maxrss) * 1024;
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Progress as a live line on a terminal, as periodic log lines otherwise.
class Progress {
 public:
  Progress(std::int64_t total_steps, double end_time, std::int64_t first_step)
      : total_steps_(total_steps), first_step_(first_step), end_time_(end_time), terminal_(isatty(STDERR_FILENO) != 0),
        log_(componentLogger("bedload.run")), start_(Clock::now()), last_(start_) {}

  void update(std::int64_t step, double time) {
    if ((step & 255) != 0) return;
    const double since_last = std::chrono::duration<double>(Clock::now() - last_).count();
    if (since_last < (terminal_ ? 0.5 : 30.0)) return;
    last_ = Clock::now();
    const double elapsed = secondsSince(start_);
    const double rate = static_cast<double>(step - first_step_) / std::max(elapsed, 1e-9);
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
  std::int64_t total_steps_, first_step_;
  double end_time_;
  bool terminal_;
  std::shared_ptr<spdlog::logger> log_;
  Clock::time_point start_, last_;
};

struct ScheduledNode {
  std::string name;
  Node* node;
  std::size_t entry;  // its entry in the workflow's schedule
};

Node* asNode(const Workflow& workflow, const std::string& name) {
  return dynamic_cast<Node*>(workflow.find(name)->object.get());
}

std::vector<ScheduledNode> nodesAt(const Workflow& workflow, ScheduleEntry::When when) {
  std::vector<ScheduledNode> nodes;
  for (std::size_t e = 0; e < workflow.schedule.size(); ++e)
    if (workflow.schedule[e].when == when)
      for (const auto& name : workflow.schedule[e].run) nodes.push_back({name, asNode(workflow, name), e});
  return nodes;
}

// Which `every` entries are due at a step, and the simulated time their call
// covers. `every: N` is due at each multiple of N steps and covers the N
// steps from there; `every: T s` is due at the step that completes T since its
// last call and covers that time, up to the end of the step. The time a timed
// entry has gathered is part of the checkpoint.
class ScheduleClocks {
 public:
  explicit ScheduleClocks(const std::vector<ScheduleEntry>& schedule)
      : schedule_(schedule), pending_(schedule.size(), 0.0), span_(schedule.size(), 0.0),
        due_(schedule.size(), false) {}

  void advance(std::int64_t step, double time_step) {
    for (std::size_t e = 0; e < schedule_.size(); ++e) {
      const ScheduleEntry& entry = schedule_[e];
      if (entry.when != ScheduleEntry::When::Every) continue;
      if (!entry.period) {
        due_[e] = step % entry.every == 0;
        span_[e] = static_cast<double>(entry.every) * time_step;
        continue;
      }
      pending_[e] += time_step;
      due_[e] = pending_[e] >= *entry.period * (1.0 - 1e-9);
      span_[e] = pending_[e];
      if (due_[e]) pending_[e] = 0.0;
    }
  }
  bool due(std::size_t entry) const { return due_[entry]; }
  double span(std::size_t entry) const { return span_[entry]; }
  // Where the call's span ends, for a call at `time` (the start of the step).
  double end(std::size_t entry, double time, double time_step) const {
    return schedule_[entry].period ? time + time_step : time + span_[entry];
  }

  void save(const StateWriter& group) const { group.put("pending_time", pending_); }
  void restore(const StateReader& group) {
    if (group.has("pending_time")) group.get("pending_time", pending_);
  }

 private:
  const std::vector<ScheduleEntry>& schedule_;
  std::vector<double> pending_;  // simulated time since the last call of each timed entry
  std::vector<double> span_;
  std::vector<bool> due_;
};

void writeMeta(OutputStore& output, const Workflow& workflow, const RunContext& context) {
  output.writeString("/meta/workflow", workflow.resolved().dump(2));
  output.writeString("/meta/version", kVersion);
  output.writeString("/meta/git_revision", gitRevision());
  output.writeInt("/meta/seed", static_cast<std::int64_t>(context.seed()));
  output.writeInt("/meta/threads", context.threads());
  output.flush();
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

// The workflow record a restart must match: what decides the steps
// (components, graph, schedule, time step, seed, plugin versions), not the end
// time, the parameters that feed it, or where the files are.
nlohmann::json restartRecord(nlohmann::json resolved) {
  for (const char* key : {"file", "parameters", "name"}) resolved.erase(key);
  resolved["run"].erase("end_time");
  resolved["run"].erase("time_step_reason");
  for (auto& plugin : resolved["plugins"]) plugin.erase("file");
  return resolved;
}

// The workflow record a branch must match: a restart's, less the time step,
// the parameters that set it, the contact stiffness (the rigid-grain rule's
// ratio, a numerical setting in the rigid limit; the pairs' constants are
// computed again at the start), the Verlet skin and its lookahead, how often the
// grains are reordered in memory, the fluid forces' sampling
// period, the fluid's own step and the start of the averages (numerical
// settings that leave the state's layout as it is).
nlohmann::json branchRecord(nlohmann::json resolved) {
  resolved = restartRecord(std::move(resolved));
  for (const char* key : {"time_step", "time_step_auto"}) resolved["run"].erase(key);
  for (auto& [name, component] : resolved["components"].items())
    for (const char* key : {"time_step_fraction", "stiffness_ratio", "skin_ratio", "skin_lookahead_steps",
                            "reorder_interval", "resample_period", "fluid_time_step", "average_start"})
      component["params"].erase(key);
  return resolved;
}

// Where the records of two workflows first differ, for a message; "" when they match.
std::string recordDifference(const nlohmann::json& checkpoint_record, const nlohmann::json& record) {
  const auto patch = nlohmann::json::diff(checkpoint_record, record);
  if (patch.empty()) return "";
  return patch.front().value("path", std::string("/")) + " (" + std::to_string(patch.size()) + " difference(s))";
}

// What restarts and branches both refuse: a failed checkpoint, or a workflow
// whose `record` differs from the checkpoint's (`allowed` says what may differ).
template <class Record>
std::string stateProblem(const Workflow& workflow, const CheckpointFile& checkpoint, Record&& record,
                         const std::string& allowed) {
  const CheckpointHeader& header = checkpoint.header();
  if (header.failed)
    return "checkpoint " + checkpoint.file().string() + " holds the state at a failure (" + header.message +
           "), for inspection; start from the last good checkpoint, checkpoint.h5 in the run folder";
  const std::string difference = recordDifference(record(header.workflow), record(workflow.resolved()));
  if (difference.empty()) return "";
  return "the workflow differs from the one checkpoint " + checkpoint.file().string() + " was written by, at " +
         difference + "; " + allowed;
}

std::string endTimeProblem(const CheckpointFile& checkpoint, const Workflow& workflow, const RunOptions& options) {
  const double time = checkpoint.header().time;
  if (!reachesEnd(time, workflow, options)) return "";
  return "checkpoint " + checkpoint.file().string() + " is at t = " + std::to_string(time) +
         " s, already at or past the end time " + std::to_string(options.until.value_or(workflow.run.end_time)) +
         " s (extend the run with --until)";
}

// The earliest start of an average in a resolved workflow (infinity without averages).
double earliestAverageStart(const nlohmann::json& resolved) {
  double earliest = HUGE_VAL;
  for (const auto& [name, component] : resolved.at("components").items())
    earliest = std::min(earliest, component.at("params").value("average_start", HUGE_VAL));
  return earliest;
}

std::filesystem::path folderOf(const CheckpointFile& checkpoint) {
  return std::filesystem::weakly_canonical(checkpoint.file()).parent_path();
}

bool inFolder(const CheckpointFile& checkpoint, const std::filesystem::path& folder) {
  return folderOf(checkpoint) == std::filesystem::weakly_canonical(folder);
}

// The periodic checkpoints: at each multiple of `every` simulated seconds (none without `every`).
class CheckpointClock {
 public:
  CheckpointClock(std::optional<double> every, double start) : every_(every) { advance(start); }
  // True once for each multiple that `time` reaches.
  bool due(double time) {
    if (!every_ || time < next_ * (1.0 - 1e-12)) return false;
    advance(time);
    return true;
  }

 private:
  void advance(double time) {
    if (every_) next_ = (std::floor(time / *every_ + 1e-9) + 1.0) * *every_;
  }
  std::optional<double> every_;
  double next_ = HUGE_VAL;
};

// One call of node `name` in `phase`: an allocation that fails in it becomes a
// SimulationError naming the node, not a bare std::bad_alloc.
template <class Call>
void callNode(const std::string& name, const char* phase, Call&& call) {
  try {
    call();
  } catch (const std::bad_alloc&) {
    throw SimulationError(fmt::format("out of memory in '{}' ({}): the machine could not give it the memory it asked "
                                      "for; `bedload check` prints the scene's estimate",
                                      name, phase));
  }
}

class Runner {
 public:
  // `source`: the checkpoint a restart continues or a branch starts from (null: a new run).
  Runner(Workflow& workflow, const RunOptions& options, const CheckpointFile* source)
      : workflow_(workflow), options_(options), source_(source), branch_(!options.branch_from.empty()),
        output_(options.out_dir / "profiles.h5"),
        context_(workflow.run.time_step, workflow.run.seed, options.threads, options.out_dir, output_),
        clocks_(workflow.schedule), log_(componentLogger("bedload.run")) {
    context_.watchStopSignal(&g_stop_signal);
  }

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
                         std::to_string(context_.step()) + ", t = " + std::to_string(context_.time()) +
                         " s; checkpoint written to " + checkpointFile().string();
      }
    } catch (const CheckpointError& e) {
      if (!state_loaded_) throw;  // the checkpoint's state is refused: nothing was run, no output touched
      fail(result, e.what());
    } catch (const StopRequested& e) {  // before the first step: no state worth a checkpoint
      fail(result, fmt::format("interrupted by signal {} {}; start the run again", g_stop_signal.load(), e.what()));
    } catch (const SimulationError& e) {
      fail(result, e.what());
    } catch (const std::bad_alloc&) {  // outside the nodes' calls (restoring or writing the state)
      fail(result, "out of memory in the runtime: the machine could not give it the memory it asked for");
    } catch (const std::exception& e) {  // an output that cannot be written
      const auto full = diskFullReason(options_.out_dir);
      fail(result, full ? fmt::format("{}: {}; {}", e.what(), *full, kFreeSpaceAdvice) : std::string(e.what()));
    }
    finalizeAll(result);
    publishOutputs(result);
    result.summary = summary(result, secondsSince(start));
    writeSummary(result.summary);
    return result;
  }

 private:
  std::filesystem::path checkpointFile() const { return options_.out_dir / "checkpoint.h5"; }

  void fail(RunResult& result, const std::string& reason) {
    result.status = RunStatus::Failed;
    result.message = fmt::format("step {}, t = {:.6g} s: {}", context_.step(), context_.time(), reason);
    steps_done_ = context_.step();
    if (initialized_ < workflow_.nodesInGraphOrder().size())
      log_->error("no checkpoint of the failed state: it failed before every node was ready");
    else if (const auto full = diskFullReason(options_.out_dir))
      log_->error("no checkpoint of the failed state: {}", *full);
    else
      saveFailedCheckpoint(result.message);
  }

  // The last of profiles.h5; when it cannot be written (a full disk) the run fails and the file stays as of the
  // last checkpoint.
  void publishOutputs(RunResult& result) {
    try {
      output_.publish();
    } catch (const std::exception& e) {
      const auto full = diskFullReason(options_.out_dir);
      const std::string reason = full ? fmt::format("{}; {}", *full, kFreeSpaceAdvice) : std::string(e.what());
      log_->error("could not finish {}: {}", output_.file().string(), reason);
      if (result.status == RunStatus::Failed) return;
      result.status = RunStatus::Failed;
      result.message = fmt::format("step {}, t = {:.6g} s: {} could not be written ({}); it holds the run as of the "
                                   "last checkpoint", context_.step(), context_.time(), output_.file().string(), reason);
    }
  }

  // summary.json, on a disk that may be full: a failure is logged, the run's status stands.
  void writeSummary(const nlohmann::json& summary) {
    try {
      writeJsonAtomically(options_.out_dir / "summary.json", summary);
    } catch (const std::exception& e) {
      log_->error("could not finish the outputs: {}", e.what());
    }
  }

  void stepThrough(std::int64_t total_steps, double end_time) {
    for (const auto& name : workflow_.nodesInGraphOrder()) {
      callNode(name, "initialize", [&] { asNode(workflow_, name)->initialize(context_); });
      ++initialized_;
    }
    std::int64_t step = 0;
    if (source_ != nullptr) {
      step = restoreAll(*source_);
      state_loaded_ = true;
    } else {
      state_loaded_ = true;
      runOnce(nodesAt(workflow_, ScheduleEntry::When::Start), "at start");
    }
    first_step_ = step;
    const auto every = nodesAt(workflow_, ScheduleEntry::When::Every);
    Progress progress(total_steps, end_time, first_step_);
    const auto loop_start = Clock::now();
    CheckpointClock checkpoints(options_.checkpoint_every, context_.time());
    const double dt = workflow_.run.time_step;
    for (; step < total_steps && g_stop_signal == 0 && context_.endReason().empty(); ++step) {
      context_.advanceTo(step);
      clocks_.advance(step, dt);
      for (const auto& scheduled : every) {
        if (!clocks_.due(scheduled.entry)) continue;
        context_.setCall(clocks_.span(scheduled.entry), clocks_.end(scheduled.entry, context_.time(), dt));
        const auto node_start = Clock::now();
        callNode(scheduled.name, "a step", [&] { scheduled.node->execute(context_); });
        stage_seconds_[scheduled.name] += secondsSince(node_start);
      }
      progress.update(step, context_.time());
      if (checkpoints.due(static_cast<double>(step + 1) * workflow_.run.time_step)) saveCheckpoint(step + 1);
    }
    progress.finish();
    stepping_seconds_ = secondsSince(loop_start);
    context_.advanceTo(step);
    steps_done_ = step;
    if (!context_.endReason().empty()) {
      log_->info("ended at t = {:.6g} s before the end time {:.6g} s: {}", context_.time(), end_time,
                 context_.endReason());
      context_.summary()["ended_early"] = context_.endReason();
    }
    saveCheckpoint(step);
    if (g_stop_signal == 0) runOnce(nodesAt(workflow_, ScheduleEntry::When::End), "at end");
  }

  // `at: start` and `at: end` entries: one call, covering no simulated time.
  void runOnce(const std::vector<ScheduledNode>& nodes, const char* phase) {
    context_.setCall(0.0, context_.time());
    for (const auto& scheduled : nodes) callNode(scheduled.name, phase, [&] { scheduled.node->execute(context_); });
  }

  CheckpointHeader checkpointHeader(std::int64_t step) const {
    CheckpointHeader header;
    header.version = kVersion;
    header.git_revision = gitRevision();
    header.step = step;
    header.time = static_cast<double>(step) * workflow_.run.time_step;
    header.threads = options_.threads;
    header.seed = workflow_.run.seed;
    header.workflow = workflow_.resolved();
    header.summary = context_.summary();
    return header;
  }

  // The data of every port, then every node's own state, under /nodes/<name>/.
  void saveState(const StateWriter& root) const {
    clocks_.save(root.group("schedule"));
    const StateWriter nodes = root.group("nodes");
    for (const auto& name : workflow_.nodesInGraphOrder()) {
      const Node* node = asNode(workflow_, name);
      const StateWriter group = nodes.group(name);
      const StateWriter ports = group.group("ports");
      for (const auto& [port, data] : node->providedOutputs()) data->saveState(ports.group(port));
      node->saveState(group.group("state"));
    }
  }

  // A checkpoint that cannot be written is reported (writeCheckpoint removes it); the run goes on,
  // unless the disk is full: then it stops (checkpoint.h5 stays the last good one).
  void saveCheckpoint(std::int64_t step) {
    try {
      writeCheckpoint(checkpointFile(), checkpointHeader(step), [this](const StateWriter& root) { saveState(root); });
      output_.publish();
      log_->info("checkpoint at step {}, t = {:.6g} s: {}", step, static_cast<double>(step) * workflow_.run.time_step,
                 checkpointFile().string());
    } catch (const std::exception& e) {
      if (const auto full = diskFullReason(options_.out_dir))
        throw SimulationError(fmt::format("cannot write the checkpoint: {}; {}; {}", *full, lastCheckpointNote(),
                                          kFreeSpaceAdvice));
      log_->error("could not write the checkpoint at step {}: {}", step, e.what());
    }
  }

  std::string lastCheckpointNote() const {
    if (!std::filesystem::exists(checkpointFile())) return "no checkpoint was written before (--resume starts afresh)";
    return checkpointFile().string() + " is the last good one";
  }

  // The state as the failure left it, for inspection; checkpoint.h5 stays the last good one.
  void saveFailedCheckpoint(const std::string& message) {
    const auto file = options_.out_dir / "checkpoint_failed.h5";
    CheckpointHeader header = checkpointHeader(context_.step());
    header.failed = true;
    header.message = message;
    try {
      writeCheckpoint(file, header, [this](const StateWriter& root) { saveState(root); });
      log_->error("state at the failure written to {} (marked failed)", file.string());
    } catch (const std::exception& e) {
      log_->error("could not write {}: {}", file.string(), e.what());
    }
  }

  // The step the restored state is at: the checkpoint's, or for a branch the
  // nearest step of this run's time step to the checkpoint's time.
  std::int64_t continuingStep(const CheckpointHeader& header) const {
    if (!branch_) return header.step;
    return static_cast<std::int64_t>(std::llround(header.time / workflow_.run.time_step));
  }

  // Restores ports, then nodes (whose restore may read their inputs); returns the next step.
  std::int64_t restoreAll(const CheckpointFile& checkpoint) {
    const StateReader nodes = checkpoint.root().group("nodes");
    const auto order = workflow_.nodesInGraphOrder();
    for (const auto& name : order) {
      const StateReader ports = nodes.group(name).group("ports");
      for (const auto& [port, data] : asNode(workflow_, name)->providedOutputs()) data->restoreState(ports.group(port));
    }
    const CheckpointHeader& header = checkpoint.header();
    const std::int64_t step = continuingStep(header);
    context_.advanceTo(step);
    context_.summary() = header.summary;
    if (checkpoint.root().has("schedule")) clocks_.restore(checkpoint.root().group("schedule"));
    for (const auto& name : order) asNode(workflow_, name)->restoreState(nodes.group(name).group("state"), context_);
    if (branch_) {
      output_.writeString("/meta/branched_from", checkpoint.file().string());
      output_.writeDoubles("/meta/branched_at_time", {header.time}, "s");
      log_->info("branched from {} (t = {:.6g} s, step {} of {:.4g} s) at step {} of {:.4g} s", checkpoint.file().string(),
                 header.time, header.step, header.workflow["run"].value("time_step", 0.0), step,
                 workflow_.run.time_step);
    } else {
      output_.writeInt("/meta/restarted_at_step", header.step);
      log_->info("restarted from {} at step {}, t = {:.6g} s", checkpoint.file().string(), header.step, header.time);
    }
    return step;
  }

  // Every node finalises, even after a failure, so that its outputs are complete.
  // The nodes that were initialised (a failure in an initialize leaves the later ones untouched).
  void finalizeAll(RunResult& result) {
    const auto names = workflow_.nodesInGraphOrder();
    for (const auto& name : std::span(names).first(initialized_)) {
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
    const std::int64_t stepped = steps_done_ - first_step_;
    summary["workflow"] = workflow_.name;
    summary["version"] = kVersion;
    summary["git_revision"] = gitRevision();
    summary["seed"] = workflow_.run.seed;
    summary["threads"] = options_.threads;
    summary["wall_seconds"] = wall_seconds;  // of this run (since the restart, for a restarted one)
    summary["simulated_time"] = context_.time();
    summary["dt"] = workflow_.run.time_step;
    summary["steps"] = steps_done_;
    summary["n_particles"] = particles;
    summary["stepping_seconds"] = stepping_seconds_;  // the time loop alone, without set-up and finalising
    summary["simulated_seconds_per_wall_second"] =  // of the time loop: the figure a user pays by
        static_cast<double>(stepped) * workflow_.run.time_step / std::max(stepping_seconds_, 1e-9);
    summary["particle_steps_per_second"] =
        static_cast<double>(particles) * static_cast<double>(stepped) / std::max(stepping_seconds_, 1e-9);
    summary["stage_seconds"] = stage_seconds_;  // wall time of each node's steps in the time loop
    summary["peak_rss_bytes"] = peakResidentBytes();
    if (source_ != nullptr && !branch_) summary["restarted_at_step"] = first_step_;
    if (source_ != nullptr && branch_) {
      summary["branched_from"] = source_->file().string();
      summary["branched_at_time"] = source_->header().time;
    }
    summary["checkpoint"] = checkpointFile().string();
    summary["status"] = statusName(result.status);
    if (!result.message.empty()) summary["message"] = result.message;
    return summary;
  }

  Workflow& workflow_;
  const RunOptions& options_;
  const CheckpointFile* source_;
  bool branch_;
  OutputStore output_;
  RunContext context_;
  ScheduleClocks clocks_;
  std::size_t initialized_ = 0;  // nodes whose initialize has returned, in graph order
  bool state_loaded_ = false;    // the checkpoint's state restored and checked, or a new run's start
  std::shared_ptr<spdlog::logger> log_;
  std::int64_t first_step_ = 0;
  std::int64_t steps_done_ = 0;
  double stepping_seconds_ = 0.0;
  std::map<std::string, double> stage_seconds_;
};

}  // namespace

std::int64_t stepCount(double end_time, double time_step) {
  if (const std::string problem = stepCountProblem(end_time, time_step); !problem.empty())
    throw std::overflow_error(problem);
  return static_cast<std::int64_t>(std::ceil(end_time / time_step - 1e-9));
}

std::string stepCountProblem(double end_time, double time_step) {
  if (!(time_step > 0.0) || end_time / time_step <= kMostSteps) return "";
  return fmt::format("t = {:.4g} s at a step of {:.4g} s is {:.3g} steps, more than the {:.0e} a run may take (about 30 "
                     "years at a million steps a second); shorten the run (spinup_time, average_time, "
                     "--until)",
                     end_time, time_step, end_time / time_step, kMostSteps);
}

std::string restartProblem(const Workflow& workflow, const CheckpointFile& checkpoint, const RunOptions& options) {
  const std::string problem = stateProblem(workflow, checkpoint, restartRecord,
                                           "a restart must run the same components, graph, schedule, time step and "
                                           "seed (--branch-from starts a new run from the state with another time "
                                           "step or averaging start)");
  if (!problem.empty()) return problem;
  if (!inFolder(checkpoint, options.out_dir))
    return "a restart continues in the checkpoint's run folder " + folderOf(checkpoint).string() + ", not in " +
           options.out_dir.string();
  return endTimeProblem(checkpoint, workflow, options);
}

std::string branchProblem(const Workflow& workflow, const CheckpointFile& checkpoint, const RunOptions& options) {
  const std::filesystem::path& file = checkpoint.file();
  const std::string problem = stateProblem(workflow, checkpoint, branchRecord,
                                           "a branch may change only the time step (run.time_step, "
                                           "time_step_fraction), the contact stiffness (stiffness_ratio), the Verlet "
                                           "skin (skin_ratio, skin_lookahead_steps), the grains' memory order (reorder_interval), the fluid forces' "
                                           "sampling period (resample_period), the fluid's step (fluid_time_step), "
                                           "the end time and the averaging start (average_start)");
  if (!problem.empty()) return problem;
  // The checkpoint's last step ran at time - dt: averages starting later than that have no sample.
  const double started = earliestAverageStart(checkpoint.header().workflow);
  const double last_step_time = checkpoint.header().time - checkpoint.header().workflow["run"].value("time_step", 0.0);
  if (started <= last_step_time)
    return "checkpoint " + file.string() + " is at t = " + std::to_string(checkpoint.header().time) +
           " s, after its run's averages started (t = " + std::to_string(started) +
           " s): a branch starts from a state before any average (write one at the end of the spin-up with "
           "--until)";
  if (inFolder(checkpoint, options.out_dir))
    return "a branch starts a new run folder: give an --out other than the checkpoint's folder " +
           options.out_dir.string() + " (--restart continues that run)";
  return endTimeProblem(checkpoint, workflow, options);
}

bool reachesEnd(double time, const Workflow& workflow, const RunOptions& options) {
  return time >= options.until.value_or(workflow.run.end_time) * (1.0 - 1e-12);
}

namespace {

// The checkpoint a restart continues or a branch starts from, checked; none for a new run.
std::optional<CheckpointFile> openSource(const Workflow& workflow, const RunOptions& options) {
  std::optional<CheckpointFile> source;
  if (!options.restart.empty()) {
    source.emplace(options.restart);  // throws CheckpointError for an unusable file
    if (const std::string problem = restartProblem(workflow, *source, options); !problem.empty())
      throw CheckpointError(problem);
  } else if (!options.branch_from.empty()) {
    source.emplace(options.branch_from, BuildMatch::Any);
    if (const std::string problem = branchProblem(workflow, *source, options); !problem.empty())
      throw CheckpointError(problem);
  }
  return source;
}

void warnOfDifferences(const CheckpointFile& source, const RunOptions& options) {
  const auto log = componentLogger("bedload.run");
  if (source.header().threads != options.threads && options.branch_from.empty())
    log->warn("the checkpoint was written with {} thread(s), this run uses {}: the sums of contact forces go in "
              "another order, so the results are not bit-identical to the uninterrupted run",
              source.header().threads, options.threads);
  if (!source.sameBuild())
    log->warn("the checkpoint was written by bedload {} ({}), this is {} ({}): the branch starts from its state",
              source.header().version, source.header().git_revision, kVersion, gitRevision());
}

}  // namespace

RunResult runWorkflow(Workflow& workflow, const RunOptions& options) {
  const std::optional<CheckpointFile> source = openSource(workflow, options);
  std::filesystem::create_directories(options.out_dir);
  logToFile(options.out_dir / "run.log", !options.restart.empty());
#ifdef _OPENMP
  omp_set_num_threads(options.threads);
#endif
  if (source) warnOfDifferences(*source, options);
  writeJsonAtomically(options.out_dir / "resolved_workflow.json", workflow.resolved());
  SignalGuard signals;
  RunResult result = Runner(workflow, options, source ? &*source : nullptr).run();
  closeLogFile();
  return result;
}

void writeJsonAtomically(const std::filesystem::path& file, const nlohmann::json& value) {
  const auto temporary = file.string() + ".tmp";
  std::ofstream out(temporary);
  out << value.dump(2) << '\n';
  out.close();
  if (!out) {  // a full disk: the previous file stays
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("cannot write " + file.string());
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace bedload
