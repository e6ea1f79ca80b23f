// Grid1D, the one vertical axis of the fluid and the profiles, and the exact
// sphere parts of slice_volumes.hpp on it. Conservation: the parts of a sphere
// over cells that cover it sum to 4/3 pi r^3, those of a sphere cut by the
// bottom to the closed-form cap; a segment's fractions sum to 1. A cell lost or
// counted twice at either end (an off-by-one in cellsOverlapping) moves a sum
// by a whole cap, 1e-3 of the volume or more, against a tolerance of 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bedload/data/grid_1d.hpp"
#include "bedload/dem/slice_volumes.hpp"

namespace bedload {
namespace {

double sphereVolume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

double partsOnGrid(const Grid1D& grid, double z, double r) {
  double sum = 0.0;
  forEachCellOfSphere(grid, z, r, [&](std::size_t k, double part) {
    EXPECT_LT(k, grid.cells());
    sum += part;
  });
  return sum;
}

TEST(Grid1D, SlicesHaveTheirThicknessFromTheBottom) {
  const Grid1D grid = Grid1D::slices(-0.01, 1.0e-3, 20);
  ASSERT_EQ(grid.cells(), 20u);
  EXPECT_DOUBLE_EQ(grid.bottom(), -0.01);
  EXPECT_NEAR(grid.top(), 0.01, 1e-15);
  EXPECT_EQ(grid.centres()[3], -0.01 + 3.5 * 1.0e-3);
  EXPECT_EQ(grid.cellOf(-0.01), 0u);
  EXPECT_EQ(grid.cellOf(-0.0095), 0u);
  EXPECT_EQ(grid.cellOf(0.0095), 19u);
  EXPECT_EQ(grid.cellOf(0.011), grid.cells()) << "above the grid";
  EXPECT_EQ(grid.cellOf(-0.02), grid.cells()) << "below the grid";
  EXPECT_EQ(grid.cellsOverlapping(-0.0095, -0.0072), (std::pair<std::size_t, std::size_t>{0, 3}));
  EXPECT_EQ(grid.cellsOverlapping(-0.05, -0.02).second, grid.cellsOverlapping(-0.05, -0.02).first) << "below: none";
  EXPECT_EQ(grid.cellsOverlapping(0.02, 0.05).second, grid.cellsOverlapping(0.02, 0.05).first) << "above: none";
}

TEST(Grid1D, SpherePartsSumToTheSphereOnSlicesAndStretchedCells) {
  for (const Grid1D& grid : {Grid1D::slices(0.0, 7.0e-4, 100), Grid1D::stretched(0.0, 0.07, 60, 1.04)}) {
    for (const double r : {2.0e-4, 1.5e-3, 3.0e-3, 9.0e-3}) {
      for (const double z : {0.0101, 0.02537, 0.041}) {
        EXPECT_NEAR(partsOnGrid(grid, z, r), sphereVolume(r), 1e-12 * sphereVolume(r)) << "z " << z << " r " << r;
      }
    }
  }
}

TEST(Grid1D, SphereCutByTheBottomKeepsItsCap) {
  const Grid1D grid = Grid1D::slices(0.0, 5.0e-4, 40);
  const double r = 3.0e-3, z = 1.0e-3;  // the part below the grid is a cap of height r - z
  const double below = r - z;
  const double cap = std::numbers::pi * below * below * (3.0 * r - below) / 3.0;
  EXPECT_NEAR(partsOnGrid(grid, z, r), sphereVolume(r) - cap, 1e-12 * sphereVolume(r));
  EXPECT_EQ(partsOnGrid(grid, -0.01, r), 0.0) << "wholly below";
  EXPECT_EQ(partsOnGrid(grid, 0.04, r), 0.0) << "wholly above";
}

TEST(Grid1D, SegmentFractionsSumToOne) {
  const Grid1D grid = Grid1D::stretched(0.0, 0.05, 40, 1.05);
  double sum = 0.0;
  std::size_t cells = 0;
  forEachCellOfSegment(grid, 0.031, 0.0042, [&](std::size_t, double fraction) {
    sum += fraction;
    ++cells;
  });
  EXPECT_NEAR(sum, 1.0, 1e-13);
  EXPECT_GT(cells, 3u);
  std::size_t hit = grid.cells();
  forEachCellOfSegment(grid, 0.02, 0.02, [&](std::size_t k, double fraction) {
    hit = k;
    EXPECT_EQ(fraction, 1.0);
  });
  EXPECT_EQ(hit, grid.cellOf(0.02)) << "a horizontal segment counts wholly in its cell";
}

}  // namespace
}  // namespace bedload
