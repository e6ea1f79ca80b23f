// The contact kernel's first pass (touching_pairs.hpp): the scalar listing of
// the touching pairs, which hosts without AVX-512 run, against the AVX-512 form
// this host runs, over a jittered bidisperse gas of 400 spheres (many batches of
// 128 listed pairs, a partial last one, a fifth of the pairs touching, some
// pairs separating). Both forms must give the same lanes, bit for bit, and the
// same pair list afterwards; the touching pairs must be the ones an Eigen
// loop finds from |b| <= r_i + r_j, pair for pair, and a pair at exactly
// r_i + r_j (delta = 0), across the periodic boundary, counts as touching.
// A scalar loop that sums |b|^2 in another order, drops a lane, misses a tail
// pair or clears the wrong pair differs in its bits or its lists, so it fails.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "bedload/dem/neighbour_list.hpp"
#include "bedload/interfaces/touching_pairs.hpp"
#include "support/dem_scenes.hpp"

namespace bedload {
namespace {

constexpr int kHistorySize = 3;

// What one listing of the whole pair list gives: every batch's touching lanes
// in order, and the pair list after it.
struct Listing {
  std::vector<std::int32_t> offset, i, j;
  std::vector<double> bx, by, bz, distance_squared, reach;
  ContactPairs pairs;
};

template <class ListBatch>
Listing listAll(const Particles& particles, ContactPairs pairs, ListBatch list_batch) {
  Listing out{{}, {}, {}, {}, {}, {}, {}, {}, std::move(pairs)};
  TouchingPairs batch;
  for (std::size_t first = 0; first < out.pairs.size(); first += TouchingPairs::kBatch) {
    const std::size_t count = std::min(TouchingPairs::kBatch, out.pairs.size() - first);
    const std::size_t touching = list_batch(particles, out.pairs, first, count, batch);
    for (std::size_t lane = 0; lane < touching; ++lane) {
      out.offset.push_back(static_cast<std::int32_t>(first) + batch.offset[lane]);
      out.i.push_back(batch.i[lane]);
      out.j.push_back(batch.j[lane]);
      out.bx.push_back(batch.bx[lane]);
      out.by.push_back(batch.by[lane]);
      out.bz.push_back(batch.bz[lane]);
      out.distance_squared.push_back(batch.distance_squared[lane]);
      out.reach.push_back(batch.reach[lane]);
    }
  }
  return out;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool sameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

// A gas of 3 and 6 mm spheres, listed with a wide skin, then jittered so that
// many listed pairs overlap; every pair starts loaded with a history and a force,
// so the ones apart are cleared.
struct Gas {
  Particles particles;
  NeighbourList neighbours{0.6 * test::kDiameter, 0.0, kHistorySize};
};

void prepareGas(Gas& gas) {
  std::mt19937_64 generator(7);
  gas.particles = test::jitteredListedGas(gas.neighbours, generator);
  ContactPairs& pairs = gas.neighbours.pairs();
  pairs.history.setRandom();
  pairs.force.setRandom();
  for (std::size_t c = 0; c < pairs.size(); ++c) pairs.loaded[c] = c % 2 == 0 ? 1 : 0;
}

TEST(TouchingPairs, ScalarListingGivesTheBitsOfTheAvx512One) {
  if (!BEDLOAD_AVX512_LISTING) GTEST_SKIP() << "built without AVX-512: both listings are the scalar loop";
  Gas gas;
  prepareGas(gas);
  const ContactPairs& pairs = gas.neighbours.pairs();
  ASSERT_GT(pairs.size(), 3 * TouchingPairs::kBatch);
  ASSERT_NE(pairs.size() % 8, 0u) << "the last batch should end inside a vector";
  const Listing scalar = listAll(gas.particles, pairs, listTouchingPairsScalar);
  const Listing vector = listAll(gas.particles, pairs, listTouchingPairs);
  ASSERT_GT(scalar.offset.size(), pairs.size() / 10);
  EXPECT_TRUE(sameBits(scalar.offset, vector.offset));
  EXPECT_TRUE(sameBits(scalar.i, vector.i));
  EXPECT_TRUE(sameBits(scalar.j, vector.j));
  EXPECT_TRUE(sameBits(scalar.bx, vector.bx));
  EXPECT_TRUE(sameBits(scalar.by, vector.by));
  EXPECT_TRUE(sameBits(scalar.bz, vector.bz));
  EXPECT_TRUE(sameBits(scalar.distance_squared, vector.distance_squared));
  EXPECT_TRUE(sameBits(scalar.reach, vector.reach));
  EXPECT_TRUE(sameBits(scalar.pairs.loaded, vector.pairs.loaded));
  EXPECT_TRUE(sameBits(scalar.pairs.history, vector.pairs.history));
  EXPECT_TRUE(sameBits(Eigen::MatrixXd(scalar.pairs.force), Eigen::MatrixXd(vector.pairs.force)));
}

// Each form against the geometry: touching iff |b| <= r_i + r_j, apart pairs
// cleared and unloaded, touching ones kept and loaded.
void expectTheTouchingPairsOf(const Gas& gas, const Listing& listing, const char* form) {
  const Particles& p = gas.particles;
  const ContactPairs& before = gas.neighbours.pairs();
  std::size_t lane = 0;
  for (std::size_t c = 0; c < before.size(); ++c) {
    const Eigen::Index i = before.first[c], j = before.second[c];
    const Eigen::Vector3d b = p.position.col(j) - p.position.col(i) +
                              Eigen::Vector3d(before.shift_x[c] * p.box.length_x, before.shift_y[c] * p.box.length_y, 0.0);
    const double reach = p.radius[static_cast<std::size_t>(i)] + p.radius[static_cast<std::size_t>(j)];
    const bool touches = b.norm() <= reach;
    const auto col = static_cast<Eigen::Index>(c);
    ASSERT_EQ(listing.pairs.loaded[c], touches ? 1 : 0) << form << ", pair " << c;
    if (touches) {
      ASSERT_LT(lane, listing.offset.size()) << form;
      EXPECT_EQ(listing.offset[lane], static_cast<std::int32_t>(c)) << form;
      EXPECT_NEAR(listing.distance_squared[lane], b.squaredNorm(), 1e-12 * reach * reach) << form;
      EXPECT_EQ(listing.pairs.history.col(col), before.history.col(col)) << form << ", pair " << c;
      ++lane;
    } else if (before.loaded[c] != 0) {
      EXPECT_TRUE(listing.pairs.history.col(col).isZero() && listing.pairs.force.col(col).isZero())
          << form << ": pair " << c << " separated and kept its history or force";
    }
  }
  EXPECT_EQ(lane, listing.offset.size()) << form;
}

TEST(TouchingPairs, BothListingsFindThePairsWithinReach) {
  Gas gas;
  prepareGas(gas);
  expectTheTouchingPairsOf(gas, listAll(gas.particles, gas.neighbours.pairs(), listTouchingPairsScalar), "scalar");
  expectTheTouchingPairsOf(gas, listAll(gas.particles, gas.neighbours.pairs(), listTouchingPairs), "dispatched");
}

// Spheres of diameter 1 in a box of 8: sphere 1 at x = 7.5 is, through its
// image shifted by -L_x, at exactly r_0 + r_1 = 1 from sphere 0 at x = 0.5
// (delta = 0: touching in both forms); sphere 2 is 3.5 away.
TEST(TouchingPairs, ASphereAtExactlyReachAcrossTheBoundaryTouches) {
  Particles p;
  p.box.length_x = p.box.length_y = 8.0;
  const int unit = p.addClass({"unit", 1.0, 1.0, false});
  p.add(unit, {0.5, 4.0, 1.0});
  p.add(unit, {7.5, 4.0, 1.0});
  p.add(unit, {4.0, 4.0, 1.0});
  for (const auto form : {listTouchingPairsScalar, listTouchingPairs}) {
    ContactPairs pairs(kHistorySize);
    pairs.resizeUnset(2);
    pairs.setNew(0, 0, 1, -1, 0);
    pairs.setNew(1, 0, 2, 0, 0);
    TouchingPairs batch;
    ASSERT_EQ(form(p, pairs, 0, 2, batch), 1u);
    EXPECT_EQ(batch.offset[0], 0);
    EXPECT_EQ(batch.bx[0], -1.0);
    EXPECT_EQ(batch.distance_squared[0], batch.reach[0] * batch.reach[0]);
    EXPECT_EQ(pairs.loaded[0], 1);
    EXPECT_EQ(pairs.loaded[1], 0);
  }
}

}  // namespace
}  // namespace bedload
