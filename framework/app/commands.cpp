#include "commands.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <fstream>
#include <limits>
#include <iostream>

#include "bedload/core/diagnostics.hpp"
#include "bedload/core/logging.hpp"
#include "bedload/core/plugin_loader.hpp"
#include "bedload/io/checkpoint.hpp"
#include "bedload/runtime/scene_estimate.hpp"
#include "bedload/runtime/simulation.hpp"
#include "bedload/version.hpp"
#include "bedload/workflow/yaml_values.hpp"
#include "campaign_estimate.hpp"
#include "campaign_spec.hpp"
#include "plugin_docs.hpp"

namespace bedload::app {

Registry builtinRegistry() {
  Registry registry;
  registerBuiltinTypes(registry);
  return registry;
}

int guardedCommand(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n'
              << e.diagnostics().size() << (e.diagnostics().size() == 1 ? " problem" : " problems")
              << " found; nothing was run.\n";
    return kInvalidInput;
  } catch (const SimulationError& e) {
    std::cerr << "simulation failed: " << e.what() << '\n';
    return kSimulationFailed;
  } catch (const CheckpointError& e) {
    std::cerr << "cannot start from the checkpoint: " << e.what() << "\nnothing was run.\n";
    return kInvalidInput;
  } catch (const std::bad_alloc&) {  // a run's own allocations are reported by the run (exit 3)
    std::cerr << "out of memory before the run started (reading the workflow, the plugins or the checkpoint); "
                 "nothing was run.\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kOtherError;
  }
}

namespace {

constexpr double kLongRunSeconds = 86400.0;

// The scene's size before anything is allocated: refused (exit 2) when its
// memory exceeds the limit, told when the run would last more than a day.
SceneEstimate guardSceneSize(const Workflow& workflow, const RunArguments& arguments) {
  const double end_time = arguments.until.value_or(workflow.run.end_time);
  if (const std::string problem = stepCountProblem(end_time, workflow.run.time_step);
      !problem.empty() && arguments.until)
    throw InputError({Diagnostic{{"<command line>", 1, 1}, "--until", problem}});
  const SceneEstimate estimate = estimateScene(workflow, arguments.threads, end_time);
  const double limit = arguments.max_memory_gb ? *arguments.max_memory_gb * 1.0e9 : physicalMemoryBytes();
  if (estimate.bytes > limit) {
    const ComponentInstance* largest = workflow.find(estimate.largest);
    Diagnostics diagnostics;
    diagnostics.add(largest ? largest->where : SourceLocation{arguments.workflow.string(), 0, 0},
                    largest ? "components." + largest->name : "",
                    fmt::format("the scene holds {:.3g} particles, about {} of memory; {} {} (the figures: "
                                "docs/running.md, \"Scene size\"; --max-memory sets another limit)",
                                estimate.particles, formatBytes(estimate.bytes),
                                arguments.max_memory_gb ? "--max-memory allows" : "this machine has",
                                formatBytes(limit)));
    diagnostics.throwIfAny();
  }
  if (estimate.wall_seconds > kLongRunSeconds)
    componentLogger("bedload")->warn("a long run: {}", estimate.describe(arguments.threads));
  return estimate;
}

Workflow load(const RunArguments& arguments, Registry& registry) {
  return loadWithSets(arguments.workflow, arguments.overrides, registry);
}

nlohmann::json describeParam(const ParamSpec& spec) {
  nlohmann::json param = {{"name", spec.name}, {"type", toString(spec.type)}, {"unit", spec.unit},
                          {"doc", spec.doc},   {"required", spec.required()}};
  if (spec.default_value) param["default"] = toJson(*spec.default_value);
  if (spec.min) param[spec.min_exclusive ? "exclusive_minimum" : "minimum"] = *spec.min;
  if (spec.max) param[spec.max_exclusive ? "exclusive_maximum" : "maximum"] = *spec.max;
  if (!spec.choices.empty()) param["choices"] = spec.choices;
  if (spec.reference_kind) param["reference_kind"] = toString(*spec.reference_kind);
  return param;
}

nlohmann::json describePorts(const std::vector<PortSpec>& ports) {
  auto list = nlohmann::json::array();
  for (const auto& port : ports)
    list.push_back({{"name", port.name}, {"type", port.data_type}, {"doc", port.doc}, {"optional", port.optional}});
  return list;
}

void printType(const TypeInfo& info) {
  fmt::print("{} {}  [plugin {}, {}]\n  {}\n", toString(info.kind), info.name, info.plugin, info.origin,
             info.params.doc());
  for (const auto& port : info.ports.inputs)
    fmt::print("  input  {} ({}{}): {}\n", port.name, port.data_type, port.optional ? ", optional" : "", port.doc);
  for (const auto& port : info.ports.outputs) fmt::print("  output {} ({}): {}\n", port.name, port.data_type, port.doc);
  for (const auto& spec : info.params.specs()) {
    std::string facts = toString(spec.type);
    if (!spec.unit.empty()) facts += ", " + spec.unit;
    facts += spec.default_value ? ", default " + formatValue(*spec.default_value) : spec.optional ? ", optional" : ", required";
    if (const std::string range = spec.rangeText(); !range.empty()) facts += ", " + range;
    fmt::print("    {} ({}): {}\n", spec.name, facts, spec.doc);
  }
}

}  // namespace

void printHeadline(const nlohmann::json& summary, const std::filesystem::path& out_dir) {
  const auto number = [&summary](const char* key) {
    return summary.contains(key) && summary[key].is_number() ? fmt::format("{:.4g}", summary[key].get<double>()) : "-";
  };
  const bool bedload = summary.contains("qs_star");
  if (bedload)
    fmt::print("theta = {} (theta_reynolds = {}), Q_s* = {} +- {} (Q_s = {} m^2/s), dbar_surf = {}\n", number("theta"),
               number("theta_reynolds"), number("qs_star"), number("qs_star_stderr"), number("qs"), number("dsurf_bar"));
  if (summary.contains("delta_q_star"))
    fmt::print("theta = {}: Delta Q* = {}, Delta v = {} sqrt(g d_l), z_1 = {} m, z_i = {} m{}\n", number("theta"),
               number("delta_q_star"), number("delta_v_over_sqrt_g_dl"), number("z_1"), number("z_i"),
               summary.value("model_note", std::string()).empty() ? "" : " (" + summary["model_note"].get<std::string>() + ")");
  fmt::print("results: {} and {}\n", (out_dir / "summary.json").string(), (out_dir / "profiles.h5").string());
  if (summary.contains("snapshots"))
    fmt::print("particle snapshots (ParaView): {}\n", summary["snapshots"].get<std::string>());
  if (bedload)
    fmt::print("profile plots: /usr/bin/python3 tools/plot_profiles {}  (PNGs in {})\n", out_dir.string(),
               (out_dir / "plots").string());
}

namespace {

enum class ResumePoint { Start, Checkpoint, AlreadyCompleted };

// `--resume`: a run folder whose checkpoint this build and workflow can
// continue goes on from it (options.restart); a completed run that reached the
// end is left as it is; a damaged checkpoint (set aside as checkpoint.h5.damaged),
// or one at the end of an unfinished run, starts afresh in the folder, saying why. An intact
// checkpoint of another build or workflow is refused (CheckpointError): starting
// afresh would overwrite a run that its own build can still continue.
ResumePoint resumePoint(const Workflow& workflow, RunOptions& options) {
  const bool completed = runStatus(options.out_dir) == "completed";
  const auto file = options.out_dir / "checkpoint.h5";
  if (!std::filesystem::exists(file)) return completed ? ResumePoint::AlreadyCompleted : ResumePoint::Start;
  const auto start_afresh = [&file](const std::string& reason) {
    componentLogger("bedload")->warn("resume: cannot continue from {}: {}; starting afresh", file.string(), reason);
    return ResumePoint::Start;
  };
  std::optional<CheckpointFile> checkpoint;
  try {
    checkpoint.emplace(file, BuildMatch::Any);
  } catch (const CheckpointError& e) {  // set aside for inspection, so that the fresh run's first checkpoint keeps it
    const auto aside = std::filesystem::path(file.string() + ".damaged");
    std::error_code ignored;
    std::filesystem::rename(file, aside, ignored);
    return start_afresh(std::string(e.what()) + " (set aside as " + aside.filename().string() + ")");
  }
  RunOptions without_end = options;  // the end time is checked last, so a problem found here is the problem
  without_end.until = std::numeric_limits<double>::infinity();
  std::string problem = checkpoint->sameBuild() ? restartProblem(workflow, *checkpoint, without_end)
                                                : fmt::format("it was written by bedload {} ({}), this is {} ({})",
                                                              checkpoint->header().version,
                                                              checkpoint->header().git_revision, kVersion, gitRevision());
  if (!problem.empty())
    throw CheckpointError("--resume: " + file.string() + " holds a run that this build and workflow cannot continue: " +
                          problem + ". Continue it with the build and workflow that wrote it, start a new run from its "
                          "state with --branch-from, or remove the folder to start afresh");
  if (!reachesEnd(checkpoint->header().time, workflow, options)) {
    options.restart = file;
    return ResumePoint::Checkpoint;
  }
  if (completed) return ResumePoint::AlreadyCompleted;
  return start_afresh(restartProblem(workflow, *checkpoint, options));
}

}  // namespace

Workflow loadWithSets(const std::filesystem::path& file, const std::vector<std::string>& sets, Registry& registry) {
  Diagnostics diagnostics;
  const auto overrides = parseOverrides(sets, diagnostics);
  diagnostics.throwIfAny();
  return loadWorkflow(file, overrides, registry);
}

nlohmann::json readRunSummary(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

std::filesystem::path folderLockFile(const std::filesystem::path& folder) { return folder / ".bedload.lock"; }

ProcessLock lockFolder(const std::filesystem::path& folder, const std::string& what) {
  std::filesystem::create_directories(folder);
  auto taken = ProcessLock::acquire(folderLockFile(folder), what);
  if (auto* holder = std::get_if<LockHolder>(&taken))
    throw std::runtime_error(folder.string() + " is in use by " + holder->describe() +
                             "; nothing was run: wait for it to end or stop it, or use another --out");
  auto& lock = std::get<ProcessLock>(taken);
  if (lock.previousHolder())
    componentLogger("bedload")->info("{}: took over the lock of {}, which ended without letting go", folder.string(),
                                     lock.previousHolder()->describe());
  return std::move(lock);
}

std::string runStatus(const std::filesystem::path& run_dir) {
  const auto summary = readRunSummary(run_dir);
  return summary.is_object() ? summary.value("status", std::string()) : "";
}

Registry fullRegistry() {
  Registry registry = builtinRegistry();
  PluginLoader(std::filesystem::path()).loadAll(registry);
  return registry;
}

nlohmann::json describeTypes(const Registry& registry) {
  auto types = nlohmann::json::array();
  for (const auto* info : registry.all()) {
    auto params = nlohmann::json::array();
    for (const auto& spec : info->params.specs()) params.push_back(describeParam(spec));
    types.push_back({{"kind", toString(info->kind)},
                     {"type", info->name},
                     {"plugin", info->plugin},
                     {"library", info->origin},
                     {"doc", info->params.doc()},
                     {"params", params},
                     {"inputs", describePorts(info->ports.inputs)},
                     {"outputs", describePorts(info->ports.outputs)}});
  }
  return types;
}

namespace {

// `word` as the shell reads it back: as it is when it holds only safe characters, else in single quotes.
std::string shellWord(const std::string& word) {
  const bool safe = !word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                            "0123456789_./=:+-,@%") == std::string::npos;
  if (safe) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The command that continues an interrupted run as it was started: its overrides, threads, end and checkpoints.
std::string continuation(const RunArguments& arguments, const std::filesystem::path& out_dir) {
  std::string command = "bedload run " + shellWord(arguments.workflow.string());
  for (const auto& set : arguments.overrides) command += " --set " + shellWord(set);
  command += " --threads " + std::to_string(arguments.threads);
  if (arguments.until) command += fmt::format(" --until {}", *arguments.until);
  if (arguments.checkpoint_every) command += fmt::format(" --checkpoint-every {}", *arguments.checkpoint_every);
  if (arguments.max_memory_gb) command += fmt::format(" --max-memory {}", *arguments.max_memory_gb);
  return command + " --restart " + shellWord(out_dir.string());
}

}  // namespace

int runCommand(const RunArguments& arguments) {
  if (arguments.replicas > 1) return replicasCommand(arguments);
  return guardedCommand([&] {
    Registry registry = builtinRegistry();
    Workflow workflow = load(arguments, registry);
    guardSceneSize(workflow, arguments);
    RunOptions options;
    if (!arguments.restart.empty()) options.restart = checkpointPath(arguments.restart);
    if (!arguments.branch_from.empty()) options.branch_from = checkpointPath(arguments.branch_from);
    options.out_dir = !arguments.out_dir.empty()   ? arguments.out_dir
                      : !options.restart.empty() ? options.restart.parent_path()
                                                 : std::filesystem::path("runs") / workflow.name;
    const ProcessLock lock = lockFolder(options.out_dir, "bedload run " + arguments.workflow.string());
    options.threads = arguments.threads;
    options.until = arguments.until;
    options.checkpoint_every = arguments.checkpoint_every;
    if (arguments.resume && resumePoint(workflow, options) == ResumePoint::AlreadyCompleted) {
      fmt::print("{} has completed (summary.json); nothing to resume\n", options.out_dir.string());
      return static_cast<int>(kSuccess);
    }
    const RunResult result = runWorkflow(workflow, options);
    auto log = componentLogger("bedload");
    if (result.status == RunStatus::Failed) {
      std::cerr << "simulation failed: " << result.message << "\noutputs so far are in " << options.out_dir.string()
                << '\n';
      return static_cast<int>(kSimulationFailed);
    }
    if (result.status == RunStatus::Interrupted) {  // a clean stop: continue it with --restart
      std::cerr << result.message << "; outputs so far are in " << options.out_dir.string()
                << "; continue with: " << continuation(arguments, options.out_dir) << '\n';
      return static_cast<int>(kSuccess);
    }
    log->info("done: {} steps in {:.3g} s wall; results in {}", result.summary["steps"].get<std::int64_t>(),
              result.summary["wall_seconds"].get<double>(), options.out_dir.string());
    printHeadline(result.summary, options.out_dir);
    return static_cast<int>(kSuccess);
  });
}

// One line per scheduled node: its inputs (with what it does to them and where
// they come from) and its outputs, in the order the schedule runs them.
void printDataFlow(const Workflow& workflow) {
  const auto source = [&](const std::string& node, const std::string& port) {
    for (const auto& edge : workflow.edges)
      if (edge.to_component == node && edge.to_port == port)
        return edge.from_component + "." + edge.from_port + (edge.lag > 0 ? fmt::format(", lag {}", edge.lag) : "");
    return std::string("not connected");
  };
  for (const auto& entry : workflow.schedule) {
    fmt::print("{}:\n", entry.describe());
    for (const auto& name : entry.run) {
      const ComponentInstance* instance = workflow.find(name);
      std::vector<std::string> parts;
      for (const auto& port : instance->type->ports.inputs)
        parts.push_back(fmt::format("{} {} [{}]", toString(port.access), port.name, source(name, port.name)));
      for (const auto& port : instance->type->ports.outputs) {
        const PortSpec* same = instance->type->ports.findInput(port.name);
        const bool forwarded = same != nullptr && same->access == PortAccess::Modify;
        parts.push_back((forwarded ? "passes on " : "writes ") + port.name);
      }
      fmt::print("  {} ({}): {}\n", name, instance->type->name, fmt::join(parts, "; "));
    }
  }
}

// `bedload check CAMPAIGN`: the campaign file and every case's workflow checked, and the cost of the runs to do.
int checkCampaign(const RunArguments& arguments) {
  const CampaignSpec spec = readCampaign(arguments.workflow, arguments.overrides);
  const auto cases = casesOf(spec);
  checkCases(spec, cases);
  fmt::print("{}: valid campaign: {} cases, each workflow valid\n", arguments.workflow.string(), cases.size());
  return estimateCampaign(spec, campaignFolder(spec, arguments.out_dir), arguments.threads);
}

int checkCommand(const RunArguments& arguments) {
  return guardedCommand([&] {
    if (isCampaignFile(arguments.workflow)) return checkCampaign(arguments);
    Registry registry = builtinRegistry();
    const Workflow workflow = load(arguments, registry);
    const SceneEstimate estimate = guardSceneSize(workflow, arguments);
    if (arguments.data_flow) printDataFlow(workflow);
    fmt::print("{}: valid: {} components, time step {:.4g} s{}, {} steps to t = {:.4g} s\n",
               arguments.workflow.string(), workflow.components.size(), workflow.run.time_step,
               workflow.run.auto_time_step ? " (auto, " + workflow.run.time_step_reason + ")" : "",
               stepCount(workflow.run.end_time, workflow.run.time_step), workflow.run.end_time);
    fmt::print("scene: {}\n", estimate.describe(arguments.threads));
    return static_cast<int>(kSuccess);
  });
}

int pluginsCommand(bool as_json, const std::filesystem::path& markdown_dir) {
  return guardedCommand([&] {
    const Registry registry = fullRegistry();
    if (!markdown_dir.empty()) {
      const int changed = writePluginDocs(registry, markdown_dir);
      fmt::print("parameter tables: {} README(s) updated under {}\n", changed, markdown_dir.string());
      return static_cast<int>(kSuccess);
    }
    if (as_json) {
      nlohmann::json plugins = nlohmann::json::array();
      for (const auto& plugin : registry.plugins())
        plugins.push_back({{"name", plugin.name}, {"version", plugin.version}, {"file", plugin.file.string()}});
      std::cout << nlohmann::json{{"plugins", plugins}, {"types", describeTypes(registry)}}.dump(2) << '\n';
      return static_cast<int>(kSuccess);
    }
    for (const auto& plugin : registry.plugins())
      fmt::print("plugin {} {} ({})\n", plugin.name, plugin.version, plugin.file.string());
    fmt::print("\n");
    for (const auto* info : registry.all()) printType(*info);
    return static_cast<int>(kSuccess);
  });
}

int schemaCommand(const std::filesystem::path& out_dir) {
  return guardedCommand([&] {
    const Registry registry = fullRegistry();
    for (const auto& [name, schema] : generateSchemas(registry)) {
      const auto file = out_dir / name;
      std::filesystem::create_directories(file.parent_path());
      std::ofstream(file) << schema.dump(2) << '\n';
    }
    fmt::print("wrote schemas to {}\n", out_dir.string());
    return static_cast<int>(kSuccess);
  });
}

}  // namespace bedload::app
