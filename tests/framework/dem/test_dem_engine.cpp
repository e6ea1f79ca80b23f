// The DEM engine on many-particle scenes.
//  - Energy: an elastic (e_n = 1), frictionless gas of 300 bidisperse spheres
//    between two walls keeps kinetic + spring energy within 1e-4 relative over
//    1e5 steps (e_n = 0.98, a 2 % perturbation, loses several percent).
//  - Neighbour search: after every rebuild and many steps of motion the touching
//    pairs (and every pair within the Verlet range) equal the brute-force
//    O(N^2) set, each pair listed once and as (larger, smaller) sphere (equal
//    ones as (smaller id, larger id)), for size ratios 2 and 4 and a box that is
//    no multiple of the cell, and in a box so narrow (4.7 d under 2 d spheres)
//    that the large spheres' stencil (5 cells) is wider than the box (3 cells);
//    the same with margins that grow with each sphere's speed (half of the
//    spheres starting at rest). Listing by the resting skin alone while
//    rebuilding by the grown margins misses touching pairs and fails it.
//  - The lookahead rebuilds the list of a gas less often than one skin does.
//  - The lookahead's cost balance: a cubic lattice of equal spheres 0.01 d
//    apart (6 partners within one skin each, 5 in the top and bottom layers),
//    all moving at v, gets margins skin / 2 + v sqrt(25 d dt / (n v)), n the
//    mean partner count, to 1e-12 (a partner miscounted by one,
//    or K off by 4 %, fails it); the same spheres spread 3 d apart (no partner)
//    keep the longest lookahead; before any step (dt = 0) the longest too.
//  - A settled bidisperse bed: the force on the fixed bottom equals the weight
//    of the grains within 1e-3, and the largest overlap stays below 1e-3 d at the
//    rigid-grain stiffness k_n = 1e4 P_max d.
//  - Reproducibility: two runs with the same thread count are bit-identical;
//    the neighbour search, split between threads, lists the same pairs in the
//    same order on 1, 2 and 3 threads (joining the threads' blocks in reverse
//    order fails it).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include "bedload/beds/packing.hpp"
#include "bedload/dem/neighbour_list.hpp"
#include "support/dem_scenes.hpp"

namespace bedload {
namespace {

double totalEnergy(const DemEngine& engine) {
  return engine.particles().kineticEnergy() + engine.contacts().elastic_energy;
}

TEST(Energy, ElasticFrictionlessGasConservesEnergy) {
  std::mt19937_64 generator(7);
  Particles gas = test::randomGas(300, 2.0, 4, 0.06, 0.03, 0.5, generator);
  auto law = test::springDashpot(1.0, 0.0, 2.0e4);
  law->prepare(gas);
  DemEngine engine(gas, law, test::settingsWithGravity(Eigen::Vector3d::Zero()));
  engine.initialize();
  const double m = ParticleClass{"sphere", test::kDiameter, test::kDensity, false}.mass();
  const double dt = 0.02 * law->binaryContactTime(0.5 * test::kDiameter, m, 0.5 * test::kDiameter, m, 1.0);
  const double initial = totalEnergy(engine);
  double worst = 0.0;
  std::size_t collisions_seen = 0;
  for (std::int64_t step = 1; step <= 100000; ++step) {
    engine.step(dt, step);
    collisions_seen += engine.contacts().touching;
    if (step % 100 == 0) worst = std::max(worst, std::abs(totalEnergy(engine) - initial) / initial);
  }
  EXPECT_GT(collisions_seen, 100000u);  // the gas did collide
  EXPECT_LT(worst, 1e-4);
}

using PairSet = std::set<std::pair<std::int64_t, std::int64_t>>;

// Pairs of ids with |b| < r_i + r_j + extra, by the minimum image, in O(N^2).
PairSet bruteForcePairs(const Particles& p, double extra) {
  PairSet pairs;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Eigen::Vector3d b = p.position.col(static_cast<Eigen::Index>(j)) - p.position.col(static_cast<Eigen::Index>(i));
      b.x() -= p.box.length_x * std::nearbyint(b.x() / p.box.length_x);
      b.y() -= p.box.length_y * std::nearbyint(b.y() / p.box.length_y);
      if (b.norm() < p.radius[i] + p.radius[j] + extra) pairs.insert({p.id[i], p.id[j]});
    }
  }
  return pairs;
}

// Pairs of the Verlet list within r_i + r_j + extra (extra = 0: touching);
// `entries` counts the list's entries among them (more than the set: a pair listed twice).
PairSet listedPairs(const Particles& p, const ContactPairs& list, double extra, std::size_t* entries = nullptr) {
  PairSet pairs;
  if (entries) *entries = 0;
  for (std::size_t c = 0; c < list.size(); ++c) {
    const auto i = static_cast<std::size_t>(list.first[c]), j = static_cast<std::size_t>(list.second[c]);
    const Eigen::Vector3d shift(list.shift_x[c] * p.box.length_x, list.shift_y[c] * p.box.length_y, 0.0);
    const Eigen::Vector3d b =
        p.position.col(static_cast<Eigen::Index>(j)) + shift - p.position.col(static_cast<Eigen::Index>(i));
    if (b.norm() < p.radius[i] + p.radius[j] + extra) {
      pairs.insert(std::minmax(p.id[i], p.id[j]));
      if (entries) ++*entries;
    }
  }
  return pairs;
}

TEST(NeighbourSearch, MatchesBruteForceAfterManyStepsOfMotion) {
  struct Case {
    double ratio, box;
    std::size_t count;
  };
  // 0.0437 m: not a multiple of any cell edge. 4.7 d: just above twice the range of a large pair.
  // Margins that grow with speed (over 400 steps); in the narrow box they are capped by its width.
  const double dt = 2.0e-6;
  for (const double lookahead : {0.0, 400.0 * dt})
  for (const Case& scene : {Case{2.0, 0.0437, 400}, Case{4.0, 0.0437, 400}, Case{2.0, 4.7 * test::kDiameter, 80}}) {
    std::mt19937_64 generator(11);
    Particles gas = test::randomGas(scene.count, scene.ratio, scene.ratio > 3.0 ? 20 : 4, scene.box, 0.05, 1.0,
                                    generator);
    if (lookahead > 0.0)  // half the spheres at rest: margins of every size, many equal ones
      for (Eigen::Index i = 0; i < gas.velocity.cols(); i += 2) gas.velocity.col(i).setZero();
    auto law = test::springDashpot(0.8, 0.3, 2.0e4);
    law->prepare(gas);
    const double skin = 0.3 * test::kDiameter;
    DemSettings settings = test::settingsWithGravity(Eigen::Vector3d(0.0, 0.0, -9.81), skin);
    settings.skin_lookahead = lookahead;
    DemEngine engine(gas, law, settings);
    engine.initialize();
    const std::string label = "ratio " + std::to_string(scene.ratio) + ", box " + std::to_string(scene.box) +
                              ", lookahead " + std::to_string(lookahead);
    std::int64_t compared = 0, touching = 0;
    for (std::int64_t step = 1; step <= 4000; ++step) {
      engine.step(dt, step);
      if (step % 200 != 0) continue;
      const ContactPairs& list = engine.neighbours().pairs();
      const PairSet near = bruteForcePairs(gas, 0.0);
      std::size_t entries = 0;
      EXPECT_EQ(listedPairs(gas, list, 0.0, &entries), near) << label << ", step " << step;
      EXPECT_EQ(entries, near.size()) << label << ", step " << step << ": a pair listed twice";
      // The pair's orientation keys its history: (larger, smaller), equal spheres (smaller id, larger id).
      for (std::size_t c = 0; c < list.size(); ++c) {
        const auto i = static_cast<std::size_t>(list.first[c]), j = static_cast<std::size_t>(list.second[c]);
        EXPECT_TRUE(gas.radius[i] > gas.radius[j] || (gas.radius[i] == gas.radius[j] && gas.id[i] < gas.id[j]))
            << label << ", step " << step << ": pair (" << gas.id[i] << ", " << gas.id[j] << ") listed the wrong way";
      }
      // Every pair closer than the unused half of the skin must be listed.
      for (const auto& pair : near) EXPECT_TRUE(listedPairs(gas, list, skin).count(pair)) << "missing pair";
      touching += static_cast<std::int64_t>(near.size());
      ++compared;
    }
    EXPECT_GT(engine.neighbours().rebuildCount(), 5) << label << ": the motion should force rebuilds";
    EXPECT_GT(touching, 20) << label << ": the spheres should collide";
    EXPECT_EQ(compared, 20);
  }
}

// Rebuilds of the list of a moving gas over 2000 steps, with margins grown over `lookahead` (s).
std::int64_t gasRebuilds(double lookahead) {
  std::mt19937_64 generator(17);
  Particles gas = test::randomGas(300, 2.0, 4, 0.0437, 0.05, 1.0, generator);
  auto law = test::springDashpot(0.8, 0.3, 2.0e4);
  law->prepare(gas);
  DemSettings settings = test::settingsWithGravity(Eigen::Vector3d(0.0, 0.0, -9.81), 0.3 * test::kDiameter);
  settings.skin_lookahead = lookahead;
  DemEngine engine(gas, law, settings);
  engine.initialize();
  for (std::int64_t step = 1; step <= 2000; ++step) engine.step(2.0e-6, step);
  return engine.neighbours().rebuildCount();
}

TEST(NeighbourSearch, TheLookaheadRebuildsLessOften) {
  const std::int64_t one_skin = gasRebuilds(0.0), grown = gasRebuilds(400 * 2.0e-6);
  EXPECT_GT(one_skin, 10);
  EXPECT_LT(grown, one_skin / 2) << "one skin: " << one_skin << " rebuilds, margins grown over 400 steps: " << grown;
}

// A periodic cubic lattice of 6 x 6 x 6 spheres of diameter d, `spacing` apart
// centre to centre, all moving at `speed` along x; its list (lookahead at
// most 150 dt) built twice at step `build_step` (the second build counts the
// partners on the first).
std::vector<double> latticeMargins(double spacing, double speed, double dt, double build_step) {
  const double d = test::kDiameter, skin = 0.05 * d;
  Particles lattice;
  lattice.box = {6.0 * spacing, 6.0 * spacing};
  const int grains = lattice.addClass({"grains", d, test::kDensity, false});
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i)
        lattice.add(grains, spacing * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5), Eigen::Vector3d(speed, 0.0, 0.0));
  NeighbourList list(skin, 150.0 * dt, 1);
  list.update(lattice, build_step, true);
  list.update(lattice, build_step, true);
  return list.margins();
}

TEST(NeighbourSearch, TheLookaheadBalancesRebuildsAgainstPairs) {
  const double d = test::kDiameter, rest = 0.025 * d, speed = 1.0, dt = 1.0e-6;
  const double partners = (4.0 * 6.0 + 2.0 * 5.0) / 6.0;  // the top and bottom layers (open z) have 5
  const double balanced = std::sqrt(25.0 * d * dt / (partners * speed));
  ASSERT_LT(balanced, 150.0 * dt);  // the balance is what sets the lookahead here
  for (const double margin : latticeMargins(1.01 * d, speed, dt, dt)) EXPECT_NEAR(margin, rest + balanced * speed, 1e-12 * d);
  for (const double margin : latticeMargins(3.0 * d, speed, dt, dt)) EXPECT_NEAR(margin, rest + 150.0 * dt * speed, 1e-12 * d);
  for (const double margin : latticeMargins(1.01 * d, speed, dt, 0.0))
    EXPECT_NEAR(margin, rest + 150.0 * dt * speed, 1e-12 * d);
}

TEST(SettledBed, BottomCarriesTheWeightWithSmallOverlaps) {
  Particles bed;
  bed.box = {0.03, 0.03};
  const std::size_t small_count = layerCount(0.61, bed.box, 2.0, test::kDiameter);
  const std::size_t large_count = layerCount(0.61, bed.box, 1.0, 2.0 * test::kDiameter);
  const int bottom = bed.addClass({"bottom", test::kDiameter, test::kDensity, true});
  const int small = bed.addClass({"small", test::kDiameter, test::kDensity, false, small_count});
  const int large = bed.addClass({"large", 2.0 * test::kDiameter, test::kDensity, false, large_count});
  std::mt19937_64 generator(3);
  double top = addRoughBottom(bed, bottom, 0.0, generator);
  top = addLooseLattice(bed, small, small_count, top, 1.2, generator);
  addLooseLattice(bed, large, large_count, top, 1.2, generator);
  const double g = 9.81;
  auto law = test::rigidGrainLaw(0.5, 0.4, 1.0e4);
  law->prepare(bed);
  DemEngine engine(bed, law, test::settingsWithGravity(Eigen::Vector3d(0.0, 0.0, -g)));
  engine.initialize();
  const double dt = 0.1 * smallestContactTime(bed, *law, 1.0);
  double weight = 0.0;
  for (std::size_t i = 0; i < bed.size(); ++i) weight += bed.fixed[i] ? 0.0 : bed.mass[i] * g;
  std::int64_t step = 0;
  double time = 0.0;
  while (time < 0.3 || bed.kineticEnergy() > 1e-12 * weight * test::kDiameter) {
    engine.step(dt, ++step);
    time += dt;
    ASSERT_LT(time, 3.0) << "the bed did not settle";
  }
  double bottom_force = 0.0;
  for (std::size_t i = 0; i < bed.size(); ++i)
    if (bed.fixed[i]) bottom_force += bed.force(2, static_cast<Eigen::Index>(i)) + bed.mass[i] * g;
  EXPECT_NEAR(-bottom_force, weight, 1e-3 * weight);
  EXPECT_LT(engine.contacts().max_overlap_ratio, 1e-3);
  EXPECT_GT(engine.contacts().max_overlap_ratio, 1e-5);  // the contacts do carry load
}

// The pair list (its pairs, their order and images) built on `threads` threads.
ContactPairs listOnThreads(int threads) {
  omp_set_num_threads(threads);
  std::mt19937_64 generator(13);
  Particles gas = test::randomGas(400, 2.0, 4, 0.0437, 0.05, 1.0, generator);
  NeighbourList list(0.3 * test::kDiameter, 0.0, 1);
  list.update(gas, 0.0, true);
  omp_set_num_threads(1);
  return list.pairs();
}

TEST(NeighbourSearch, TheListIsTheSameOnAnyThreadCount) {
  const ContactPairs serial = listOnThreads(1);
  ASSERT_GT(serial.size(), 200u);
  for (const int threads : {2, 3}) {
    const ContactPairs parallel = listOnThreads(threads);
    EXPECT_EQ(parallel.first, serial.first) << threads << " threads";
    EXPECT_EQ(parallel.second, serial.second) << threads << " threads";
    EXPECT_EQ(parallel.shift_x, serial.shift_x) << threads << " threads";
    EXPECT_EQ(parallel.shift_y, serial.shift_y) << threads << " threads";
  }
}

Eigen::Matrix3Xd runGas(int threads) {
  omp_set_num_threads(threads);
  std::mt19937_64 generator(5);
  Particles gas = test::randomGas(300, 2.0, 4, 0.05, 0.03, 1.0, generator);
  auto law = test::springDashpot(0.5, 0.4, 2.0e4);
  law->prepare(gas);
  DemEngine engine(gas, law, test::settingsWithGravity(Eigen::Vector3d(0.0, 0.0, -9.81)));
  engine.initialize();
  for (std::int64_t step = 1; step <= 3000; ++step) engine.step(2.0e-6, step);
  omp_set_num_threads(1);
  return gas.position;
}

TEST(Reproducibility, SameThreadCountGivesIdenticalRuns) {
  EXPECT_EQ(runGas(2), runGas(2));
  EXPECT_EQ(runGas(1), runGas(1));
}

}  // namespace
}  // namespace bedload
