// `bedload run WORKFLOW --replicas K`: K runs of the workflow that differ only
// in their seed, side by side, and their ensemble result (ensemble.hpp).
//
// Each replica is a child `bedload run` in OUT/replicas/seed<S>/ (log next to
// it, seed<S>.out) with --threads max(1, N / K); max(1, N / that) run at once,
// so `--threads 2 --replicas 4` runs two one-thread replicas at a time (on this
// project's scenes one process per core is faster than two threads in one).
// --until, --checkpoint-every and --resume pass through to every replica, so
// an interrupted ensemble resumes with the same command plus --resume.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>

#include "bedload/core/diagnostics.hpp"
#include "bedload/core/logging.hpp"
#include "case_pool.hpp"
#include "commands.hpp"
#include "ensemble.hpp"

namespace bedload::app {

namespace {

// The arguments of the replica with seed `seed` (the ensemble's own options without --replicas and --out).
std::vector<std::string> replicaArguments(const RunArguments& arguments, const std::filesystem::path& folder,
                                          std::uint64_t seed, int threads) {
  std::vector<std::string> words = {"run", arguments.workflow.string(), "--out", folder.string(), "--threads",
                                    std::to_string(threads)};
  for (const auto& set : arguments.overrides) words.insert(words.end(), {"--set", set});
  words.insert(words.end(), {"--set", fmt::format("seed={}", seed)});
  if (arguments.until) words.insert(words.end(), {"--until", fmt::format("{:.17g}", *arguments.until)});
  if (arguments.checkpoint_every)
    words.insert(words.end(), {"--checkpoint-every", fmt::format("{:.17g}", *arguments.checkpoint_every)});
  if (arguments.resume) words.push_back("--resume");
  if (arguments.max_memory_gb) words.insert(words.end(), {"--max-memory", fmt::format("{:.17g}", *arguments.max_memory_gb)});
  return words;
}

struct EnsembleStart {
  std::uint64_t first_seed;
  std::string workflow_name;
};

// The workflow's seed and name; throws InputError when it has no `seed` parameter to vary.
EnsembleStart ensembleStart(const RunArguments& arguments) {
  Registry registry = builtinRegistry();
  const Workflow workflow = loadWithSets(arguments.workflow, arguments.overrides, registry);
  if (!declaresSeed(workflow))
    throw InputError({arguments.workflow.string(), 1, 1}, "parameters.seed",
                     "--replicas runs the workflow with seeds seed, seed + 1, ..., but it declares no parameter "
                     "`seed` (add `seed: {default: 1}` to its parameters and use ${seed} as run.seed)");
  return {workflow.run.seed, workflow.name};
}

}  // namespace

int replicasCommand(const RunArguments& arguments) {
  return guardedCommand([&] {
    const EnsembleStart start = ensembleStart(arguments);
    const auto seeds = replicaSeeds(start.first_seed, arguments.replicas);
    const auto out = arguments.out_dir.empty() ? std::filesystem::path("runs") / start.workflow_name : arguments.out_dir;
    const int threads_each = std::max(1, arguments.threads / arguments.replicas);
    const int slots = std::max(1, arguments.threads / threads_each);
    const ProcessLock lock = lockFolder(out, fmt::format("bedload run {} --replicas {}", arguments.workflow.string(),
                                                         arguments.replicas));
    auto log = componentLogger("bedload.replicas");
    std::vector<std::size_t> pending;
    for (std::size_t k = 0; k < seeds.size(); ++k)
      if (!arguments.resume || runStatus(replicaFolder(out, seeds[k])) != "completed") pending.push_back(k);
    log->info("{} replicas (seeds {} to {}) in {}: {} to run, {} at a time with {} thread(s) each", seeds.size(),
              seeds.front(), seeds.back(), (out / "replicas").string(), pending.size(), slots, threads_each);
    std::filesystem::create_directories(out / "replicas");
    const auto folder = [&](std::size_t k) { return replicaFolder(out, seeds[k]); };
    const auto run_log = [&](std::size_t k) { return folder(k).string() + ".out"; };
    LocalCaseSource source(
        std::move(pending), [&](std::size_t k, const std::string&) { log->info("seed {}: started", seeds[k]); },
        [&](std::size_t k, const std::string& outcome) { log->info("seed {}: {} ({})", seeds[k], outcome, run_log(k)); });
    installCampaignStopHandlers();
    runCases(source,
             {[&](std::size_t k) {
                return launchProcess(bedloadProgram(), replicaArguments(arguments, folder(k), seeds[k], threads_each),
                                     run_log(k));
              },
              [&](std::size_t k, int status) { return runOutcome(folder(k), run_log(k), status); }},
             slots);
    if (campaignStopSignal() != 0) {
      std::cerr << "stopped by signal " << campaignStopSignal() << "; continue with the same command and --resume\n";
      return static_cast<int>(kSuccess);
    }
    const auto summary = writeEnsemble(out, seeds);
    if (summary.value("status", "") != "completed") {
      std::cerr << "ensemble failed: " << summary.value("message", std::string()) << "\n";
      return static_cast<int>(kSimulationFailed);
    }
    log->info("ensemble of {} replicas: {}", seeds.size(), (out / "summary.json").string());
    printHeadline(summary, out);
    return static_cast<int>(kSuccess);
  });
}

}  // namespace bedload::app
