// The DEM stage's stable limit on the time step, dt <= 0.2 t_c (t_c the
// smallest binary contact time), on the hardest packing of the paper's beds: a
// dry bidisperse bed (four layers of 3 mm grains under two of 6 mm, 36 mm box)
// on a 0.1 slope, far below its yield (tan 0.46), must stay at rest.
//
// The binary contact time does not bound the packing's fastest modes: a small
// grain caged by large ones, and the rotation the undamped tangential springs
// drive, vibrate several times faster than a binary collision. Above the limit
// they are under-resolved and the grains of a bed that should rest jitter and
// creep. Measured (mean grain speed after 1.5 s, from rest): 1.1e-8 m/s at
// 0.15 t_c, 3.8e-6 at 0.2, 2.4e-4 at 0.22, 7.4e-4 at 0.25; and three 6 mm
// layers on their own-size bottom yield at tan 0.460 +- 0.004 (six beds) at
// 0.05-0.2 t_c and below tan 0.40 at 0.25. The test runs the bed to rest at
// the limit (mean speed below 2e-5 m/s), then steps the same bed 25 % above
// it, where the same check must fail (mean speed above 1e-4 m/s): a limit set
// too high by a quarter fails the first half, a check too loose to see the
// jitter fails the second.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <memory>

#include "bedload/dem/engine.hpp"
#include "contact_spring_dashpot/linear_spring_dashpot.hpp"
#include "stage_dem/dem_stage.hpp"
#include "stage_granular_bed/granular_bed.hpp"
#include "support/dem_scenes.hpp"
#include "support/runs.hpp"

namespace bedload {
namespace {

constexpr double kSlope = 0.1, kBox = 0.036, kRestTime = 1.5;

double meanMobileSpeed(const Particles& particles) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < particles.position.cols(); ++i)
    if (!particles.fixed[static_cast<std::size_t>(i)]) sum += particles.velocity.col(i).norm();
  return sum / static_cast<double>(particles.mobileCount());
}

Particles restingBidisperseBed(const test::TempDir& dir, double time_step_fraction) {
  const std::string text = fmt::format(R"(format: bedload-workflow/1
physics: {{slope: {}, fluid_density: 0.0}}
components:
  contacts: {{kind: contact_law, type: linear_spring_dashpot}}
  bed:
    kind: stage
    type: granular_bed
    params: {{d_small: 3.0e-3, d_large: 6.0e-3, n_small_layers: 4.0, n_large_layers: 2.0,
              domain_length_x: {}, domain_length_y: {}}}
  dem: {{kind: stage, type: dem, params: {{contact_law: contacts, time_step_fraction: {}}}}}
graph:
  - {{from: bed.particles, to: dem.particles}}
schedule:
  - {{at: start, run: [bed]}}
  - {{every: 1, run: [dem]}}
run: {{time_step: auto, end_time: {}, seed: 1}}
)",
                                       kSlope, kBox, kBox, time_step_fraction, kRestTime);
  const auto run = test::runWorkflowText(
      dir, text, {plugins::registerContactSpringDashpot, plugins::registerGranularBed, plugins::registerStageDem});
  EXPECT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  return *std::dynamic_pointer_cast<Particles>(run.node("bed").output("particles"));
}

TEST(StabilityLimit, BidisperseBedRestsAtTheLimitAndJittersAQuarterAboveIt) {
  test::TempDir dir;
  const double limit = plugins::DemStage::kStableContactTimeFraction;
  Particles bed = restingBidisperseBed(dir, limit);
  EXPECT_LT(meanMobileSpeed(bed), 2e-5) << "a bed far below its yield should rest at the stable limit";

  // The same bed and law (the workflow's defaults: e_n 0.5, mu 0.4, k_n = 1e4 P_max d), 1.25 x the limit.
  auto law = test::rigidGrainLaw(0.5, 0.4, 1.0e4, {9.81, kSlope, 0.0});
  law->prepare(bed);
  const double dt = 1.25 * limit * smallestContactTime(bed, *law, 1.0);
  DemEngine engine(bed, law, test::settingsWithGravity(slopeGravity(9.81, kSlope), 0.3 * 3.0e-3));
  engine.initialize();
  const auto steps = static_cast<std::int64_t>(0.5 / dt);
  for (std::int64_t step = 1; step <= steps; ++step) engine.step(dt, step);
  EXPECT_GT(meanMobileSpeed(engine.particles()), 1e-4) << "above the limit the resting bed should jitter";
}

}  // namespace
}  // namespace bedload
