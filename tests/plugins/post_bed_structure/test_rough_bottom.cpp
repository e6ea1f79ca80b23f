// The rough bottom and the bed-structure diagnostics (bed_structure).
//
//  - Layering order S = |sum exp(2 pi i z / d)| / N: 1 for flat layers one
//    diameter apart (to rounding), about 1 / sqrt(N) for uniform random heights.
//  - Basal slip and surface velocity are the mean v_x of the lowest and the
//    highest layer's worth of grains (the layer rule): on a linear velocity
//    profile v_x = a z they equal a times the mean height of those grains.
//  - The median height weighs volume (a median by count fails the bidisperse
//    case). Through the node: a bed that swells uniformly so that its median
//    rises 0.6 d_l warns, one rising 0.3 d_l does not, nor one whose top three
//    layers' worth of grains rise by up to 3 d_l (bedload); grains at rest at
//    theta 0.45 warn that they never moved, not at theta 0.05, nor when the
//    surface moves at twice the threshold of 1e-3 sqrt(g d_l).
//  - The cause of the monodisperse reference's liquefaction, in a dry scene
//    cheap enough for CI: three layers of 6 mm grains on a 0.42 incline. On a
//    bottom of fixed spheres of their own diameter (the default) they stay at
//    rest; on fixed 3 mm spheres (the bottom before) they flow and slide on
//    it, the lowest layer at more than 10 % of the surface velocity. Measured
//    at 2.5 s over beds 1-3: own-size bottom at rest at tan 0.42 (|v| < 1e-10
//    m/s), creeping on some beds from 0.43 (bed 2: 0.029 m/s; at 0.45 beds 1
//    and 3: 0.018, 0.003 m/s), flowing without basal slip at 0.5 (0.3 % of the
//    surface velocity); 3 mm bottom flowing at 0.19-0.25 m/s at 0.42 with the
//    lowest layer at 20-27 % of the surface velocity. 0.45 sat on the edge: a
//    0.14 % change of the stiffness set the layer of bed 1 creeping.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <functional>
#include <random>
#include <utility>

#include "contact_spring_dashpot/linear_spring_dashpot.hpp"
#include "post_bed_structure/bed_structure.hpp"
#include "stage_dem/dem_stage.hpp"
#include "stage_granular_bed/granular_bed.hpp"
#include "bedload/runtime/run_context.hpp"
#include "support/runs.hpp"

namespace bedload {
namespace {

using plugins::BedStructureSample;
using plugins::sampleBedStructure;

constexpr double kDiameter = 6.0e-3, kLength = 0.048;

Particles gridOfGrains(int layers, double layer_pitch, std::mt19937_64* jitter) {
  Particles p;
  p.box = {kLength, kLength};
  const int large = p.addClass({"large", kDiameter, 2500.0, false});
  const int per_side = static_cast<int>(kLength / kDiameter);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int k = 0; k < layers; ++k)
    for (int i = 0; i < per_side; ++i)
      for (int j = 0; j < per_side; ++j) {
        const double z = jitter ? -0.06 * uniform(*jitter) : -0.06 + k * layer_pitch;
        p.add(large, Eigen::Vector3d((i + 0.5) * kDiameter, (j + 0.5) * kDiameter, z));
      }
  return p;
}

TEST(BedStructure, LayeringOrderOfLayersAndOfRandomHeights) {
  const Particles layered = gridOfGrains(8, kDiameter, nullptr);
  EXPECT_NEAR(sampleBedStructure(layered, 0.0, 0.61).layering_order, 1.0, 1e-12);
  // Layers 1.1 d apart are out of phase with exp(2 pi i z / d): S falls far below 1.
  EXPECT_LT(sampleBedStructure(gridOfGrains(8, 1.1 * kDiameter, nullptr), 0.0, 0.61).layering_order, 0.5);
  std::mt19937_64 generator(3);
  const Particles random = gridOfGrains(8, 0.0, &generator);
  const BedStructureSample sample = sampleBedStructure(random, 0.0, 0.61);
  const double counted = static_cast<double>(random.size() - layerCount(0.61, random.box, 1.0, kDiameter));
  EXPECT_LT(sample.layering_order, 4.0 / std::sqrt(counted));
}

TEST(BedStructure, BasalAndSurfaceVelocityOfALinearProfile) {
  Particles p = gridOfGrains(8, kDiameter, nullptr);
  const double shear = 20.0;  // 1/s
  p.velocity.resize(3, static_cast<Eigen::Index>(p.size()));
  p.velocity.setZero();
  for (Eigen::Index i = 0; i < p.position.cols(); ++i) p.velocity(0, i) = shear * (p.position(2, i) + 0.07);
  const BedStructureSample sample = sampleBedStructure(p, 0.0, 0.61);
  // One layer by the rule is 0.61 * 6 / pi (1.165) lattice layers of 64 grains: 75 grains, 64 of the
  // lowest layer and 11 of the next (their order within the layer does not change the mean).
  const std::size_t layer = layerCount(0.61, p.box, 1.0, kDiameter);
  ASSERT_EQ(layer, 75u);
  const double z0 = -0.06 + 0.07, lowest = (64.0 * z0 + 11.0 * (z0 + kDiameter)) / 75.0;
  const double z7 = z0 + 7.0 * kDiameter, highest = (64.0 * z7 + 11.0 * (z7 - kDiameter)) / 75.0;
  EXPECT_NEAR(sample.basal_slip_velocity, shear * lowest, 1e-12);
  EXPECT_NEAR(sample.surface_velocity, shear * highest, 1e-12);
  EXPECT_DOUBLE_EQ(sample.basal_diameter, kDiameter);
}

BedStructureSample dryLayerOnIncline(double bottom_diameter) {
  test::TempDir dir;
  const std::string text = fmt::format(R"(format: bedload-workflow/1
physics: {{slope: 0.42, fluid_density: 0.0}}
components:
  contacts: {{kind: contact_law, type: linear_spring_dashpot}}
  bed:
    kind: stage
    type: granular_bed
    params: {{d_small: 3.0e-3, d_large: 6.0e-3, n_small_layers: 0.0, n_large_layers: 3.0, bottom_diameter: {},
              domain_length_x: {}, domain_length_y: {}}}
  dem: {{kind: stage, type: dem, params: {{contact_law: contacts}}}}
graph:
  - {{from: bed.particles, to: dem.particles}}
schedule:
  - {{at: start, run: [bed]}}
  - {{every: 1, run: [dem]}}
run: {{time_step: auto, end_time: 2.5, seed: 1}}
)",
                                       bottom_diameter, kLength, kLength);
  const auto run = test::runWorkflowText(
      dir, text, {plugins::registerContactSpringDashpot, plugins::registerGranularBed, plugins::registerStageDem});
  EXPECT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  const auto& particles = *std::dynamic_pointer_cast<Particles>(run.node("bed").output("particles"));
  return sampleBedStructure(particles, 0.0, 0.61);
}

TEST(BedStructure, MedianHeightWeighsVolume) {
  Particles p;
  p.box = {kLength, kLength};
  const int small = p.addClass({"small", kDiameter, 2500.0, false});
  const int large = p.addClass({"large", 2.0 * kDiameter, 2500.0, false});
  for (int i = 0; i < 4; ++i) p.add(small, Eigen::Vector3d((i + 0.5) * kDiameter, 0.0, -0.02));
  p.add(large, Eigen::Vector3d(0.03, 0.03, -0.01));  // 8 small grains' volume: half of it lies above -0.02
  EXPECT_DOUBLE_EQ(sampleBedStructure(p, 0.0, 0.61).median_height, -0.01);
}

// bed_structure called every 0.1 s for 3 s on a bed of random heights in [-0.06, 0], whose grains
// above z = -0.012 move at `surface_speed`; `deform` moves the grains' heights from t = 1.5 s on.
nlohmann::json bedStructureSummary(double theta, double surface_speed, const std::function<double(double)>& deform) {
  std::mt19937_64 generator(5);
  auto particles = std::make_shared<Particles>(gridOfGrains(8, 0.0, &generator));
  particles->velocity.setZero();
  for (Eigen::Index i = 0; i < particles->position.cols(); ++i)
    if (particles->position(2, i) > -0.012) particles->velocity(0, i) = surface_speed;
  const Eigen::VectorXd rest = particles->position.row(2).transpose();
  auto scene = std::make_shared<BedScene>();
  scene->theta = theta;
  scene->d_large = kDiameter;
  scene->packing_fraction = 0.61;
  scene->gravity = 9.81;
  ParamSet params;
  for (const auto& [name, value] : {std::pair{"window_layers", 2.5}, {"average_start", 0.0}, {"warning_window", 1.0},
                                    {"layering_warning", 0.15}, {"slip_warning", 0.01}, {"swell_warning", 0.5},
                                    {"motion_shields", 0.1}})
    params.set(name, value);
  plugins::BedStructure node(params);
  node.setName("structure");
  node.connectInput("particles", particles);
  node.connectInput("scene", scene);
  test::NodeContext node_context(0.1);
  RunContext& context = node_context.get();
  node.connected();
  for (std::int64_t step = 0; step <= 30; ++step) {
    context.advanceTo(step);
    for (Eigen::Index i = 0; i < particles->position.cols(); ++i)
      particles->position(2, i) = context.time() < 1.5 ? rest[i] : deform(rest[i]);
    node.execute(context);
  }
  node.finalize(context);
  return context.summary();
}

bool warns(const nlohmann::json& summary, const std::string& words) {
  if (!summary.contains("warnings")) return false;
  for (const auto& warning : summary["warnings"])
    if (warning.get<std::string>().find(words) != std::string::npos) return true;
  return false;
}

TEST(BedStructure, WarnsWhenTheBedSwellsNotWhenItsTopDilates) {
  const double bottom = -0.06, moving = 0.1;
  // Uniform swelling by a factor 1 + f about the bottom raises the median (about -0.03) by f * 0.03 = f * 5 d_l.
  const auto swelling = [&](double f) { return [=](double z) { return bottom + (z - bottom) * (1.0 + f); }; };
  const nlohmann::json swollen = bedStructureSummary(0.45, moving, swelling(0.12));
  EXPECT_TRUE(warns(swollen, "the bed swells")) << swollen.dump();
  EXPECT_NEAR(swollen.at("median_rise").get<double>() / kDiameter, 0.6, 0.05);
  EXPECT_NEAR(swollen.at("swell_warning_time").get<double>(), 3.0, 1e-9);  // the first window swollen throughout
  EXPECT_FALSE(warns(bedStructureSummary(0.45, moving, swelling(0.06)), "the bed swells"));
  // Bedload: the grains of the top 3 d_l rise by up to 3 d_l, the rest stays packed.
  const auto top_dilation = [](double z) { return z > -0.018 ? z + (z + 0.018) / 0.018 * 3.0 * kDiameter : z; };
  const nlohmann::json transport = bedStructureSummary(0.45, moving, top_dilation);
  EXPECT_FALSE(transport.contains("warnings")) << transport.dump();
  EXPECT_LT(std::abs(transport.at("median_rise").get<double>()), 1e-12);
}

TEST(BedStructure, WarnsWhenTheGrainsNeverMoveAboveTheMotionThreshold) {
  const auto still = [](double z) { return z; };
  const double threshold = 1e-3 * std::sqrt(9.81 * kDiameter);
  const nlohmann::json resting = bedStructureSummary(0.45, 0.0, still);
  EXPECT_TRUE(warns(resting, "the grains never moved")) << resting.dump();
  EXPECT_FALSE(bedStructureSummary(0.05, 0.0, still).contains("warnings"));  // below the threshold of motion
  EXPECT_FALSE(bedStructureSummary(0.45, 2.0 * threshold, still).contains("warnings"));
}

TEST(RoughBottom, GrainsRestOnABottomOfTheirOwnSizeAndSlideOnSmallerSpheres) {
  const BedStructureSample own = dryLayerOnIncline(0.0);
  EXPECT_LT(std::abs(own.surface_velocity), 1e-3) << "the layer should stay at rest on a bottom of its own size";
  const BedStructureSample smaller = dryLayerOnIncline(3.0e-3);
  EXPECT_GT(smaller.surface_velocity, 0.1) << "on 3 mm spheres the layer should flow";
  EXPECT_GT(smaller.basal_slip_velocity, 0.1 * smaller.surface_velocity) << "and slide on the bottom";
}

}  // namespace
}  // namespace bedload
