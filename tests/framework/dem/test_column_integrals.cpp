// ColumnIntegrals (O(1) per sphere) against the cell-by-cell exact caps of
// slice_volumes.hpp, on a uniform and a stretched grid, for spheres anywhere:
// inside, across the bottom or the top, wholly outside, smaller and larger
// than a cell. A coefficient or index error shows as a difference of order
// one cell's part; the tolerance, 1e-10 of the sphere's volume, is rounding
// (heights relative to the grid's middle cancel to about 1e-11 for the
// smallest spheres). Cells no sphere reaches must get exactly 0.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "bedload/dem/column_integrals.hpp"
#include "bedload/dem/slice_volumes.hpp"

namespace bedload {
namespace {

struct Case {
  double z, r;
};

std::vector<Case> spheres() {
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> height(-0.01, 0.045), radius(2e-4, 4e-3);  // the top cells stay empty
  std::vector<Case> cases;
  for (int k = 0; k < 400; ++k) cases.push_back({height(generator), radius(generator)});
  return cases;
}

void expectSameSums(const Grid1D& grid) {
  const ColumnIntegrals column(grid);
  std::vector<double> profile(grid.cells());
  for (std::size_t k = 0; k < profile.size(); ++k) profile[k] = std::sin(0.37 * static_cast<double>(k)) + 1.5;
  const auto moments = column.moments(profile);
  std::vector<double> deposited(grid.cells(), 0.0), expected(grid.cells(), 0.0);
  ColumnIntegrals::Deposit deposit(column);
  for (const auto& [z, r] : spheres()) {
    double volume = 0.0, integral = 0.0;
    const double weight = 1.0 + z;
    forEachCellOfSphere(grid, z, r, [&](std::size_t k, double part) {
      volume += part;
      integral += profile[k] * part;
      expected[k] += weight * part;
    });
    const double scale = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const auto placed = column.place(z, r);
    EXPECT_NEAR(placed.volume, volume, 1e-10 * scale) << "z " << z << " r " << r;
    EXPECT_NEAR(column.integrate(moments, placed), integral, 1e-10 * scale) << "z " << z << " r " << r;
    deposit.add(placed, weight);
  }
  deposit.finish(deposited);
  for (std::size_t k = 0; k < grid.cells(); ++k)
    if (expected[k] == 0.0) EXPECT_EQ(deposited[k], 0.0) << "cell " << k << " reached by no sphere";
    else EXPECT_NEAR(deposited[k], expected[k], 1e-10 * std::abs(expected[k])) << "cell " << k;
}

TEST(ColumnIntegrals, MatchCellByCellCapsOnAUniformGrid) { expectSameSums(Grid1D::uniform(0.0, 0.06, 100)); }

TEST(ColumnIntegrals, MatchCellByCellCapsOnAStretchedGrid) {
  expectSameSums(Grid1D::stretched(0.0, 0.06, 80, 1.03));
}

// finish() leaves the deposit empty: the fluid-force stage keeps its deposits
// from step to step, so a second sum must equal a first one bit for bit (a
// deposit that kept its sums would double every cell), and finishing an empty
// deposit adds exactly nothing.
TEST(ColumnIntegrals, DepositIsEmptyAfterFinish) {
  const Grid1D grid = Grid1D::uniform(0.0, 0.06, 100);
  const ColumnIntegrals column(grid);
  ColumnIntegrals::Deposit deposit(column);
  std::vector<std::vector<double>> sums(2, std::vector<double>(grid.cells(), 0.0));
  for (auto& sum : sums) {
    for (const auto& [z, r] : spheres()) deposit.add(column.place(z, r), 1.0 + z);
    deposit.finish(sum);
  }
  EXPECT_EQ(sums[0], sums[1]);
  std::vector<double> untouched = sums[0];
  deposit.finish(untouched);
  EXPECT_EQ(untouched, sums[0]);
}

}  // namespace
}  // namespace bedload
