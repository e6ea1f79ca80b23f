// The rough bottom and the bed-structure diagnostics (bed_structure).
//
//  - Layering order S = |sum exp(2 pi i z / d)| / N: 1 for flat layers one
//    diameter apart (to rounding), about 1 / sqrt(N) for uniform random heights.
//  - Basal slip and surface velocity are the mean v_x of the lowest and the
//    highest layer's worth of grains (the layer rule): on a linear velocity
//    profile v_x = a z they equal a times the mean height of those grains.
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
#include <random>

#include "contact_spring_dashpot/linear_spring_dashpot.hpp"
#include "post_bed_structure/bed_structure.hpp"
#include "stage_dem/dem_stage.hpp"
#include "stage_granular_bed/granular_bed.hpp"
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

TEST(RoughBottom, GrainsRestOnABottomOfTheirOwnSizeAndSlideOnSmallerSpheres) {
  const BedStructureSample own = dryLayerOnIncline(0.0);
  EXPECT_LT(std::abs(own.surface_velocity), 1e-3) << "the layer should stay at rest on a bottom of its own size";
  const BedStructureSample smaller = dryLayerOnIncline(3.0e-3);
  EXPECT_GT(smaller.surface_velocity, 0.1) << "on 3 mm spheres the layer should flow";
  EXPECT_GT(smaller.basal_slip_velocity, 0.1 * smaller.surface_velocity) << "and slide on the bottom";
}

}  // namespace
}  // namespace bedload
