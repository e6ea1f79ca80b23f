// The 1-D fluid against closed forms.
//  - Laminar film on a slope (kappa = 0): u = (g sin a / nu)(h z - z^2 / 2) within
//    0.1 % of u_max on 40 and 41 uniform cells and 41 stretched ones (a 2 % change
//    of nu fails), second order in the grid spacing on uniform and stretched grids
//    (error ratio 3.5 to 4.5 per halving).
//  - Clear water with Prandtl's mixing length over a smooth wall and a rough bed
//    (l_m = kappa (z + k_s / 30), k_s = 6 mm): the steady
//    profile against the exact balance rho (nu + (kappa z)^2 |u'|) u' = rho g sin(a) (h - z),
//    integrated finely from the same no-slip bottom, within 1 %; bed shear stress
//    rho g h sin(a) to 1e-6; in a deep flow the log-law slope du / d ln z = u* / kappa
//    within 3 % in the log layer (the model departs by 1.5 % there: viscosity, stress decrease).
//  - The implicit solver reaches the same steady state with steps 100 times apart;
//    a step stopped at its tolerance is within it of the converged step.
//  - Mixing lengths: Li & Sawamoto's integral and Prandtl's kappa (z + k_s / 30), exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "stage_fluid_1d/fluid_1d.hpp"
#include "turbulence_mixing_length/mixing_length.hpp"

namespace bedload {
namespace {

constexpr double kNu = 1.0e-6, kG = 9.81;

std::shared_ptr<plugins::Prandtl> prandtl(double kappa, double roughness = 0.0) {
  ParamSet params;
  params.set("kappa", kappa);
  params.set("roughness_diameter", roughness);
  return std::make_shared<plugins::Prandtl>(params);
}

plugins::Fluid1D makeFluid(std::shared_ptr<TurbulenceModel> model, double depth, double slope, std::int64_t cells,
                           double stretching, double tolerance = 1e-12) {
  ParamSet params;
  params.setReference("turbulence", "mixing", std::move(model));
  for (const auto& [name, value] : {std::pair{"bottom", 0.0}, std::pair{"free_surface", depth},
                                    std::pair{"stretching", stretching}, std::pair{"fluid_density", 1000.0},
                                    std::pair{"kinematic_viscosity", kNu}, std::pair{"gravity", kG},
                                    std::pair{"slope", slope}, std::pair{"fluid_time_step", 1.0},
                                    std::pair{"initial_velocity", 0.0}, std::pair{"held_bed_spinup", 0.0}, std::pair{"tolerance", tolerance},
                                    std::pair{"average_start", 0.0}})
    params.set(name, value);
  params.set("n_cells", cells);
  params.set("max_iterations", std::int64_t{200});
  params.set("group", std::string("/profiles"));
  return plugins::Fluid1D(params);
}

void runToSteadyState(plugins::Fluid1D& fluid, double dt, int steps) {
  for (int s = 0; s < steps; ++s) fluid.advance(dt);
}

double sinSlope(double slope) { return std::sin(std::atan(slope)); }

// Largest |u - exact| / u_max over the centres of a laminar film.
double laminarError(std::int64_t cells, double stretching) {
  const double depth = 1.0e-3, slope = 0.1, acceleration = kG * sinSlope(slope);
  auto fluid = makeFluid(prandtl(0.0), depth, slope, cells, stretching);
  runToSteadyState(fluid, 100.0, 60);
  const double u_max = acceleration * depth * depth / (2.0 * kNu);
  double error = 0.0;
  const auto& z = fluid.profile().grid.centres();
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double exact = acceleration / kNu * (depth * z[k] - 0.5 * z[k] * z[k]);
    error = std::max(error, std::abs(fluid.profile().velocity[k] - exact) / u_max);
  }
  return error;
}

// Even and odd cell counts: the solve eliminates from both ends and meets at the middle row.
TEST(LaminarFilm, HalfPoiseuilleProfile) {
  EXPECT_LT(laminarError(40, 1.0), 1e-3);
  EXPECT_LT(laminarError(41, 1.0), 1e-3);
  EXPECT_LT(laminarError(41, 10.0), 1e-3);
}

TEST(LaminarFilm, SecondOrderOnUniformAndStretchedGrids) {
  for (const double stretching : {1.0, 10.0}) {
    const double coarse = laminarError(20, stretching), medium = laminarError(40, stretching),
                 fine = laminarError(80, stretching);
    EXPECT_GT(coarse / medium, 3.5) << "stretching " << stretching;
    EXPECT_LT(coarse / medium, 4.5) << "stretching " << stretching;
    EXPECT_GT(medium / fine, 3.5) << "stretching " << stretching;
    EXPECT_LT(medium / fine, 4.5) << "stretching " << stretching;
  }
}

// u(z) of the exact steady balance with l_m = kappa (z + z0), by fine integration of u'(z).
std::vector<double> exactMixingLengthProfile(const std::vector<double>& z, double depth, double u_star, double kappa,
                                             double z0) {
  const auto shear = [&](double height) {
    const double l = kappa * (height + z0), stress = u_star * u_star * (1.0 - height / depth);
    return l == 0.0 ? stress / kNu : (-kNu + std::sqrt(kNu * kNu + 4.0 * l * l * stress)) / (2.0 * l * l);
  };
  std::vector<double> u(z.size());
  double position = 0.0, velocity = 0.0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    const int pieces = 2000;  // Simpson on each interval between centres
    const double h = (z[k] - position) / pieces;
    double sum = shear(position) + shear(z[k]);
    for (int i = 1; i < pieces; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * shear(position + i * h);
    velocity += sum * h / 3.0;
    position = z[k];
    u[k] = velocity;
  }
  return u;
}

TEST(ClearWater, PrandtlMixingLengthMatchesTheExactBalance) {
  const double depth = 0.04, slope = 0.01, kappa = 0.41;
  const double u_star = std::sqrt(kG * sinSlope(slope) * depth);
  for (const double roughness : {0.0, 6.0e-3}) {  // smooth wall, and a rough bed of 6 mm grains
    auto fluid = makeFluid(prandtl(kappa, roughness), depth, slope, 400, 50.0);
    runToSteadyState(fluid, 0.1, 3000);
    const auto& z = fluid.profile().grid.centres();
    const auto& u = fluid.profile().velocity;
    const std::vector<double> exact = exactMixingLengthProfile(z, depth, u_star, kappa, roughness / 30.0);
    double worst = 0.0;
    for (std::size_t k = 0; k < z.size(); ++k) worst = std::max(worst, std::abs(u[k] - exact[k]) / exact[k]);
    EXPECT_LT(worst, 0.01) << "k_s = " << roughness;
    const double driving = 1000.0 * kG * sinSlope(slope) * depth;
    EXPECT_NEAR(fluid.bedShearStress(), driving, 1e-6 * driving) << "k_s = " << roughness;
  }
}

TEST(ClearWater, LogLawNearTheBed) {
  // A deep flow (u* h / nu = 28,000) so that the log layer z+ = 100 .. 500 lies below 0.04 h.
  const double depth = 0.2, slope = 0.01, kappa = 0.41;
  const double u_star = std::sqrt(kG * sinSlope(slope) * depth);
  auto fluid = makeFluid(prandtl(kappa), depth, slope, 400, 200.0);
  runToSteadyState(fluid, 1.0, 3000);
  const Grid1D& grid = fluid.profile().grid;
  const auto& u = fluid.profile().velocity;
  const double z_low = 100.0 * kNu / u_star, z_high = 500.0 * kNu / u_star;
  const double slope_of_log = (grid.interpolate(u, z_high) - grid.interpolate(u, z_low)) / std::log(z_high / z_low);
  EXPECT_NEAR(slope_of_log, u_star / kappa, 0.03 * u_star / kappa);
}

TEST(ClearWater, SameSteadyStateWithStepsHundredTimesApart) {
  const double depth = 0.04, slope = 0.01;
  auto small_steps = makeFluid(prandtl(0.41), depth, slope, 100, 20.0);
  auto large_steps = makeFluid(prandtl(0.41), depth, slope, 100, 20.0);
  runToSteadyState(small_steps, 0.01, 30000);
  runToSteadyState(large_steps, 1.0, 300);
  const auto& a = small_steps.profile().velocity;
  const auto& b = large_steps.profile().velocity;
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-8 * b.back()) << "cell " << k;
}

// The implicit step stops once a bound on its error is below the tolerance:
// the first step of a turbulent flow from rest (far from the start: several
// Newton iterations) at tolerance 1e-6 against the same step solved to 1e-14 differs
// by at most 1e-6 of the largest velocity, in fewer iterations. (Trusting the
// bound 1e4 times more than it allows, a margin 1e4 times too large, fails it.)
TEST(ImplicitStep, AcceptedIterateIsWithinItsToleranceOfTheConvergedStep) {
  const double depth = 0.04, slope = 0.01;
  for (const double dt : {0.05, 0.2}) {
    auto loose = makeFluid(prandtl(0.41), depth, slope, 200, 20.0, 1e-6);
    auto tight = makeFluid(prandtl(0.41), depth, slope, 200, 20.0, 1e-14);
    const int loose_iterations = loose.advance(dt), tight_iterations = tight.advance(dt);
    const auto& a = loose.profile().velocity;
    const auto& b = tight.profile().velocity;
    const double largest = *std::max_element(b.begin(), b.end());
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    EXPECT_LE(worst, 1e-6 * largest) << "step " << dt;
    EXPECT_LT(loose_iterations, tight_iterations) << "step " << dt;
  }
}

plugins::LiSawamoto liSawamoto(const std::string& origin) {
  ParamSet params;
  params.set("kappa", 0.41);
  params.set("phi_max", 0.61);
  params.set("origin", origin);
  return plugins::LiSawamoto(params);
}

// The solid fraction of each cell, phi(z) at its centre.
std::vector<double> cellSolidFraction(const Grid1D& grid, const std::function<double(double)>& phi_at) {
  std::vector<double> phi(grid.cells());
  for (std::size_t k = 0; k < phi.size(); ++k) phi[k] = phi_at(0.5 * (grid.faces()[k] + grid.faces()[k + 1]));
  return phi;
}

// kappa times the open length (phi_max - phi) / phi_max integrated from 4 mm, for phi packed (0.61)
// below 4 mm, falling linearly to 0 at 6 mm, clear water above.
double openAboveTheBed(double z) {
  return 0.41 * (z <= 0.004 ? 0.0 : z >= 0.006 ? 0.001 + (z - 0.006) : std::pow(z - 0.004, 2) / (2.0 * 0.002));
}

double bedUnderLinearTransition(double z) { return z <= 0.004 ? 0.61 : z >= 0.006 ? 0.0 : 0.61 * (0.006 - z) / 0.002; }

// The cells' phi is the midpoint of a linear profile, and the midpoint rule is exact for it.
TEST(MixingLength, LiSawamotoIntegratesTheOpenFraction) {
  const Grid1D grid = Grid1D::uniform(0.0, 0.01, 100);
  const std::vector<double> phi = cellSolidFraction(grid, bedUnderLinearTransition);
  std::vector<double> length(grid.faces().size());
  liSawamoto("fluid_bottom").mixingLength(grid, phi, length);
  for (std::size_t f = 0; f < length.size(); ++f)
    EXPECT_NEAR(length[f], openAboveTheBed(grid.faces()[f]), 1e-12) << "z = " << grid.faces()[f];
}

// A bed packed (phi_max) up to 2 mm, a loose pocket (phi 0.3) from 2 to 3 mm, packed again up to 4 mm,
// then phi falling linearly to 0 at 6 mm. Integrated from the fluid's bottom the pocket adds
// kappa * 0.001 * (0.61 - 0.3) / 0.61; from the top of the packing it adds nothing. A model that
// ignored `origin` misses by 2.1e-4 m; one that started a cell late, by 1e-6 m.
TEST(MixingLength, LiSawamotoFromTheTopOfThePacking) {
  const Grid1D grid = Grid1D::uniform(0.0, 0.01, 100);
  const std::vector<double> phi = cellSolidFraction(grid, [](double z) {
    return z > 0.002 && z < 0.003 ? 0.3 : bedUnderLinearTransition(z);
  });
  const auto lengths = [&](const std::string& origin) {
    std::vector<double> length(grid.faces().size());
    liSawamoto(origin).mixingLength(grid, phi, length);
    return length;
  };
  const auto from_bottom = lengths("fluid_bottom"), from_packing = lengths("top_of_packing");
  const double pocket = 0.41 * 0.001 * (0.61 - 0.3) / 0.61;
  for (std::size_t f = 0; f < from_bottom.size(); ++f) {
    const double z = grid.faces()[f];
    EXPECT_NEAR(from_packing[f], openAboveTheBed(z), 1e-12) << "z = " << z;
    if (z >= 0.003 - 1e-12) {
      EXPECT_NEAR(from_bottom[f], pocket + openAboveTheBed(z), 1e-12) << "z = " << z;
    }
  }
}

// A layered bed: one cell at phi_max (a layer of centres) between looser cells (0.55). That cell
// alone is the top of the packing, as in YADE's HydroForceEngine; averaged to the faces
// (0.58) it would not count, and the length would start 0.6 mm lower, at the packed base (2 mm).
TEST(MixingLength, OnePackedCellIsTheTopOfThePacking) {
  const Grid1D grid = Grid1D::uniform(0.0, 0.01, 100);
  std::vector<double> phi(grid.cells(), 0.0);
  for (std::size_t k = 0; k < 30; ++k) phi[k] = k < 20 ? 0.61 : 0.55;
  phi[25] = 0.61;  // 2.5 - 2.6 mm
  std::vector<double> length(grid.faces().size());
  liSawamoto("top_of_packing").mixingLength(grid, phi, length);
  const double loose = (0.61 - 0.55) / 0.61;
  for (std::size_t f = 0; f < length.size(); ++f) {
    const double z = grid.faces()[f];
    const double open = z <= 0.0026 ? 0.0 : z <= 0.003 ? loose * (z - 0.0026) : loose * 0.0004 + (z - 0.003);
    EXPECT_NEAR(length[f], 0.41 * open, 1e-12) << "z = " << z;
  }
}

TEST(MixingLength, PrandtlWithNikuradseRoughness) {
  const Grid1D grid = Grid1D::uniform(0.01, 0.05, 8);
  std::vector<double> phi(grid.cells(), 0.0), length(grid.faces().size());
  prandtl(0.4, 6.0e-3)->mixingLength(grid, phi, length);
  for (std::size_t f = 0; f < length.size(); ++f)
    EXPECT_NEAR(length[f], 0.4 * (grid.faces()[f] - 0.01 + 2.0e-4), 1e-15);
}

}  // namespace
}  // namespace bedload
