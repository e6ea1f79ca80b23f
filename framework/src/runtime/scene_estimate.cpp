#include "bedload/runtime/scene_estimate.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

#include "bedload/runtime/simulation.hpp"

namespace bedload {

namespace {

constexpr double kBaseBytes = 24.0e6;
constexpr double kBytesPerParticle = 2.0e3;
constexpr double kBytesPerParticleAndExtraThread = 0.5e3;
constexpr double kParticleStepsPerSecondPerThread = 1.3e7;
constexpr double kSecondsPerStep = 1.85e-4;

std::string formatDuration(double seconds) {
  if (seconds < 120.0) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200.0) return fmt::format("{:.0f} min", seconds / 60.0);
  if (seconds < 2.0 * 86400.0) return fmt::format("{:.1f} h", seconds / 3600.0);
  return fmt::format("{:.3g} days", seconds / 86400.0);
}

}  // namespace

std::string formatBytes(double bytes) {
  if (bytes < 1.0e9) return fmt::format("{:.0f} MB", bytes / 1.0e6);
  return fmt::format("{:.3g} GB", bytes / 1.0e9);
}

std::string SceneEstimate::describe(int threads) const {
  return fmt::format("{:.3g} particles, {:.0f} fluid cells, about {}; {:.3g} steps, about {} on {} thread(s)", particles,
                     fluid_cells, formatBytes(bytes), steps, formatDuration(wall_seconds), threads);
}

double wallSecondsPerStep(double particles, int threads) {
  return kSecondsPerStep + particles / (kParticleStepsPerSecondPerThread * std::max(1, threads));
}

SceneEstimate estimateScene(const Workflow& workflow, int threads, double end_time, double speed_factor) {
  SceneEstimate estimate;
  double most = 0.0;
  for (const auto& instance : workflow.components) {
    const auto* node = dynamic_cast<const Node*>(instance.object.get());
    if (node == nullptr) continue;
    const PlannedSize planned = node->plannedSize();
    estimate.particles += planned.particles;
    estimate.fluid_cells += planned.fluid_cells;
    if (planned.particles > most) {
      most = planned.particles;
      estimate.largest = instance.name;
    }
  }
  const double extra_threads = std::max(0, threads - 1);
  estimate.bytes =
      kBaseBytes + estimate.particles * (kBytesPerParticle + kBytesPerParticleAndExtraThread * extra_threads);
  estimate.steps = static_cast<double>(stepCount(end_time, workflow.run.time_step));
  estimate.wall_seconds = estimate.steps * wallSecondsPerStep(estimate.particles, threads) / speed_factor;
  return estimate;
}

double physicalMemoryBytes() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace bedload
