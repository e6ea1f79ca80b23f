#include "campaign_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "bedload/runtime/scene_estimate.hpp"
#include "bedload/version.hpp"
#include "commands.hpp"

namespace bedload::app {

namespace {

struct Speed {
  double factor;  // measured over estimated time
  std::string source;
};

// How fast this build runs here against the built-in figures, from the campaign's finished runs that it wrote.
Speed measuredSpeed(const std::vector<CaseRun>& runs, const std::filesystem::path& out) {
  double estimated = 0.0, measured = 0.0;
  int count = 0;
  for (const auto& run : runs) {
    const auto summary = readRunSummary(out / run.folder);
    if (!summary.is_object() || summary.value("status", "") != "completed" ||
        summary.value("git_revision", "") != gitRevision())
      continue;
    const int threads = summary.value("threads", 1);
    estimated += summary.value("steps", 0.0) * wallSecondsPerStep(summary.value("n_particles", 0.0), threads);
    measured += summary.value("stepping_seconds", 0.0);
    ++count;
  }
  if (count > 0 && estimated > 0.0 && measured > 0.0)
    return {estimated / measured, fmt::format("{} finished run(s) of this build ran {:.2f} times the built-in figures",
                                              count, estimated / measured)};
  return {1.0, "the built-in figures (no finished run of this build in " + out.string() + ")"};
}

// Whether a component of the workflow ends the run at a target error (its end time is then the longest run).
bool endsAtATarget(const Workflow& workflow) {
  for (const auto& [name, component] : workflow.resolved().at("components").items())
    if (component.at("params").value("target_error", 0.0) > 0.0) return true;
  return false;
}

}  // namespace

int estimateCampaign(const CampaignSpec& spec, const std::filesystem::path& out, int threads) {
  const auto cases = casesOf(spec);
  const auto runs = runsOf(spec, cases);
  const Speed speed = measuredSpeed(runs, out);
  double grains = 0.0, steps = 0.0, core_seconds = 0.0, longest = 0.0;
  std::size_t to_do = 0;
  bool targeted = false;
  std::cout << fmt::format("{:<28} {:>9} {:>10} {:>11}\n", "run to do", "grains", "steps", "core-hours");
  for (const auto& run : runs) {
    if (runStatus(out / run.folder) == "completed") continue;
    Registry registry = builtinRegistry();
    const Workflow workflow = loadWithSets(spec.workflow, run.sets, registry);
    const SceneEstimate scene = estimateScene(workflow, spec.threads_per_case, workflow.run.end_time, speed.factor);
    const double run_core_seconds = scene.wall_seconds * spec.threads_per_case;
    targeted = targeted || endsAtATarget(workflow);
    grains += scene.particles;
    steps += scene.steps;
    core_seconds += run_core_seconds;
    longest = std::max(longest, scene.wall_seconds);
    ++to_do;
    std::cout << fmt::format("{:<28} {:>9.0f} {:>10.3g} {:>11.3g}\n", run.label, scene.particles, scene.steps,
                             run_core_seconds / 3600.0);
  }
  const int at_once = std::max(1, threads / spec.threads_per_case) * spec.threads_per_case;
  const double wall = std::max(core_seconds / std::min<double>(at_once, static_cast<double>(to_do) *
                                                                            spec.threads_per_case),
                               longest);
  std::cout << fmt::format(
      "campaign '{}': {} cases, {} runs ({} finished, {} to do); {:.3g} grains and {:.3g} steps to do\n"
      "speed: {}\n"
      "cost: {:.3g} core-hours, about {:.3g} h on {} thread(s) ({} case(s) at a time){}\n",
      spec.name, cases.size(), runs.size(), runs.size() - to_do, to_do, grains, steps,
      speed.source, core_seconds / 3600.0, to_do > 0 ? wall / 3600.0 : 0.0,
      threads, at_once / spec.threads_per_case,
      targeted ? "; an upper bound: target_error ends runs before their end time" : "");
  return kSuccess;
}

}  // namespace bedload::app
