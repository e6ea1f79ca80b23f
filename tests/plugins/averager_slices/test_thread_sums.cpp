// The slice averagers sum over the spheres and the contacts on the threads,
// each thread into sums of its own, added in block order. Checked on a random
// bed of 1,500 spheres of two sizes over fixed ones, with the contact forces
// of a DEM evaluation: the volume of spheres in the slices equals the spheres'
// volume (a conservation law, to 1e-12), the profiles at 2 threads equal the
// serial ones to rounding (1e-12 of each column's largest value) and repeat
// to the bit. Fails (tried): the second thread's sums left out, or added twice.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>

#include "averager_slices/slice_averager.hpp"
#include "support/dem_scenes.hpp"
#include "support/runs.hpp"

namespace bedload {
namespace {

constexpr double kBox = 0.03, kTop = 0.05, kSlice = 2.0e-3;

ParamSet sliceParams() {
  ParamSet params;
  params.set("slice_thickness", kSlice);
  params.set("z_bottom", 0.0);
  params.set("z_top", kTop);
  params.set("average_start", 0.0);
  params.set("group", std::string("/profiles"));
  return params;
}

struct Bed {
  std::shared_ptr<Particles> particles = std::make_shared<Particles>();
  std::shared_ptr<ContactNetwork> network = std::make_shared<ContactNetwork>();
  std::unique_ptr<DemEngine> engine;
};

// Spheres at random inside the slices (none crossing their ends), overlapping
// freely, with random velocities, and their contact forces.
Bed randomBed() {
  Bed bed;
  Particles& p = *bed.particles;
  p.box = {kBox, kBox};
  p.addClass({"large", 6.0e-3, test::kDensity, false});
  p.addClass({"small", 3.0e-3, test::kDensity, false});
  p.addClass({"bottom", 3.0e-3, test::kDensity, true});
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-0.2, 0.2);
  for (int i = 0; i < 1500; ++i) {
    const int class_index = i % 3;
    const double r = 0.5 * p.classes[static_cast<std::size_t>(class_index)].diameter;
    p.add(class_index, Eigen::Vector3d(kBox * unit(random), kBox * unit(random), r + (kTop - 2.0 * r) * unit(random)),
          Eigen::Vector3d(speed(random), speed(random), speed(random)));
  }
  p.fluid_drag.setRandom(3, static_cast<Eigen::Index>(p.size()));
  auto law = test::springDashpot(0.5, 0.4, 1.0e3);
  law->prepare(p);
  bed.engine = std::make_unique<DemEngine>(p, law, test::settingsWithGravity(Eigen::Vector3d(0.0, 0.0, -9.81)));
  bed.engine->initialize();
  bed.network->pairs = &bed.engine->neighbours().pairs();
  bed.network->walls = &bed.engine->neighbours().wallContacts();
  return bed;
}

template <class Averager>
std::unique_ptr<Averager> connected(const ParamSet& params, const Bed& bed, RunContext& context) {
  auto averager = std::make_unique<Averager>(params);
  averager->connectInput("particles", bed.particles);
  if constexpr (std::is_same_v<Averager, plugins::GranularStress>) averager->connectInput("contacts", bed.network);
  averager->initialize(context);
  return averager;
}

std::vector<std::vector<double>> sampleOn(int threads, Node& averager, RunContext& context) {
  omp_set_num_threads(threads);
  averager.execute(context);
  std::vector<std::vector<double>> columns;
  for (const auto& column : dynamic_cast<const Profiles&>(*averager.output("profiles")).columns())
    columns.push_back(column.values);
  return columns;
}

void expectEqualToRounding(const std::vector<std::vector<double>>& serial,
                           const std::vector<std::vector<double>>& threaded) {
  ASSERT_EQ(serial.size(), threaded.size());
  for (std::size_t c = 0; c < serial.size(); ++c) {
    double largest = 0.0;
    for (const double v : serial[c]) largest = std::max(largest, std::abs(v));
    for (std::size_t k = 0; k < serial[c].size(); ++k)
      EXPECT_NEAR(threaded[c][k], serial[c][k], 1.0e-12 * largest) << "column " << c << ", slice " << k;
  }
}

template <class Averager>
void checkThreadSums(const ParamSet& params) {
  test::NodeContext node_context;
  RunContext& context = node_context.get();
  const Bed bed = randomBed();
  const auto averager = connected<Averager>(params, bed, context);
  const int threads = omp_get_max_threads();
  const auto serial = sampleOn(1, *averager, context);
  const auto threaded = sampleOn(2, *averager, context);
  const auto again = sampleOn(2, *averager, context);
  omp_set_num_threads(threads);
  expectEqualToRounding(serial, threaded);
  EXPECT_EQ(threaded, again) << "two samples of one state on 2 threads differ";

  const Profiles& out = dynamic_cast<const Profiles&>(*averager->output("profiles"));
  const auto* phi = out.find(std::is_same_v<Averager, plugins::GranularStress> ? "_phi" : "phi");
  ASSERT_NE(phi, nullptr);
  double sliced = 0.0, spheres = 0.0;
  for (std::size_t k = 0; k < out.grid.cells(); ++k) sliced += phi->values[k] * kBox * kBox * out.grid.height(k);
  for (std::size_t i = 0; i < bed.particles->size(); ++i) spheres += 4.0 / 3.0 * std::numbers::pi * std::pow(bed.particles->radius[i], 3);
  EXPECT_NEAR(sliced, spheres, 1.0e-12 * spheres) << "the slices hold another volume than the spheres";
}

TEST(SliceThreadSums, VolumeSlicesOnTwoThreadsEqualTheSerialSumsAndHoldEverySphere) {
  checkThreadSums<plugins::VolumeSlices>(sliceParams());
}

TEST(SliceThreadSums, GranularStressOnTwoThreadsEqualsTheSerialSumsAndHoldsEverySphere) {
  ParamSet params = sliceParams();
  params.set("mu_1", 0.35);
  params.set("contact_spreading", std::string("branch"));
  checkThreadSums<plugins::GranularStress>(params);
}

}  // namespace
}  // namespace bedload
