// Fluid-particle coupling against closed forms and conservation.
//  - Terminal settling of one glass sphere (6, 4 and 3 mm) in water through
//    fluid_forces + the DEM: the velocity after 1.5 s equals the root of the
//    closure's formula beta(v) v = (rho_p - rho_f) V g (written out here),
//    within 0.5 % (a 2 % change of the closure's a moves it by 1 %), also with an
//    imposed solid fraction (hindered settling, (1 - phi)^-3.1).
//  - Averager: phi of a lattice of spheres cut by slices is exact; the integral
//    of phi over the slices times the area equals the spheres' volume to 1e-12,
//    and that of n<f_x> the total drag, for random positions crossing periodic
//    boundaries and slice edges.
//  - Sampling: in a fluid whose velocity steps from cell to cell, a sphere at
//    rest takes the drag of the closure's formula at the exact volume average
//    of the cells it spans (`sphere_average`, the shares from the cap volumes
//    written out here) or at the value of its centre's cell (`centre_cell`),
//    to 1e-12 relative (the two differ by 11 % here). The exchange holds both
//    spheres' momentum, spread over the cells each spans (`sphere_average`)
//    or all in its centre's cell (`centre_cell`, where the grain's drag
//    depends on that cell's velocity only).
//  - Ledger: in a two-way coupled run, momentum given to the grains (with what
//    they are owed) equals momentum taken from the fluid at every coupling step
//    to 1e-11 relative, also with a held-bed spin-up of the fluid (what the
//    held grains take goes to the ground, not into the ledger).
//  - Resampling: between samples the drag takes the sampled factor and each
//    step's velocity, and the momentum reaches the exchange when the sample
//    ends (closed form, 1e-12); a sphere sampled every 10 steps settles at the
//    closed-form terminal velocity; the ledger balances with samples that the
//    fluid's solves cut.
//  - Fused force pass: over 1,203 spheres on 2 threads, each sphere's force
//    equals the scalar formula beta(|u e_x - v_sample|) (u e_x - v) + buoyancy
//    to 1e-12, the ledger's held and given momentum their sums, and the
//    correction the fluid owes the grains is handed out whole.
//  - Fluctuation (yade_random_walk): a mobile and a fixed sphere at rest in a
//    uniform stream under a uniform Reynolds stress. The mobile one is dragged
//    by beta (u e_x + u') with u' its first eddy (the run's seed, its id, draw
//    0) and beta of |u e_x + u'|, to 1e-12; the fixed one by beta u e_x alone;
//    the exchange holds the streamwise drag only. The eddy stays until its
//    lifetime is over and the next one (draw 1) follows; without the
//    reference the drag is that of the mean flow.
//  - Held-bed spin-up: a laminar film (no turbulence, no grains) spun up for
//    40 s at its first solve, which itself covers 1e-2 s, has the surface
//    velocity of the steady half-Poiseuille film g sin(a) h^2 / (2 nu) within
//    1e-6 (finite volumes are exact for the parabola; a spin-up of 1 s reaches
//    45 % of it, none 0.5 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <omp.h>

#include "averager_slices/slice_averager.hpp"
#include "bedload/beds/packing.hpp"
#include "bedload/runtime/run_context.hpp"
#include "bedload/runtime/simulation.hpp"
#include "contact_spring_dashpot/linear_spring_dashpot.hpp"
#include "drag_dallavalle/dallavalle_drag.hpp"
#include "fluctuation_random_walk/random_walk.hpp"
#include "stage_dem/dem_stage.hpp"
#include "stage_fluid_1d/fluid_1d.hpp"
#include "stage_fluid_forces/fluid_forces.hpp"
#include "stage_granular_bed/granular_bed.hpp"
#include "support/dem_scenes.hpp"
#include "support/runs.hpp"
#include "turbulence_mixing_length/mixing_length.hpp"

namespace bedload {
namespace {

constexpr double kRhoF = 1000.0, kNu = 1.0e-6, kG = 9.81;

std::shared_ptr<plugins::DallavalleDrag> dallavalle() {
  ParamSet params;
  params.set("a", 0.4);
  params.set("b", 24.4);
  params.set("hindrance_exponent", 3.1);
  return std::make_shared<plugins::DallavalleDrag>(params);
}

// Root of the closure's formula, 0.5 rho_f (pi d^2 / 4) (0.4 + 24.4 nu / (v d)) (1 - phi)^-3.1 v^2
// = (rho_p - rho_f) V g: a quadratic in v.
double terminalVelocity(double d, double phi) {
  const double weight = (test::kDensity - kRhoF) * std::numbers::pi * d * d * d / 6.0 * kG;
  const double scale = 0.5 * kRhoF * std::numbers::pi * d * d / 4.0 * std::pow(1.0 - phi, -3.1);
  const double a = scale * 0.4, b = scale * 24.4 * kNu / d;  // a v^2 + b v = weight
  return (-b + std::sqrt(b * b + 4.0 * a * weight)) / (2.0 * a);
}

ParamSet walkParams() {
  ParamSet params;
  params.set("bed_elevation", 0.0);
  params.set("max_lifetime", 10.0);
  return params;
}

// fluid_forces with the closure above, full buoyancy on a level bed, the fluid sampled over each sphere.
ParamSet forcesParams() {
  ParamSet params;
  params.setReference("drag", "drag", dallavalle());
  params.set("buoyancy", std::string("full"));
  params.set("hindrance", std::string("local"));
  params.set("imposed_solid_fraction", 0.0);
  params.set("sampling", std::string("sphere_average"));
  params.set("sphere_slices", std::string("exact"));
  params.set("gravity", kG);
  params.set("slope", 0.0);
  params.set("resample_period", 0.0);
  return params;
}

// fluid_forces with `params`, connected to the spheres and the fluid and initialised.
std::unique_ptr<plugins::FluidForces> connectedForces(const ParamSet& params, std::shared_ptr<Particles> particles,
                                                      std::shared_ptr<FluidProfile> fluid, RunContext& context) {
  auto forces = std::make_unique<plugins::FluidForces>(params);
  forces->connectInput("particles", std::move(particles), PortAccess::Accumulate);
  forces->connectInput("fluid", std::move(fluid));
  forces->initialize(context);
  return forces;
}

double settle(double d, const std::string& hindrance, double phi, double resample_period = 0.0) {
  const double dt = 1.0e-4;
  test::NodeContext node_context(dt);
  RunContext& context = node_context.get();
  auto particles = std::make_shared<Particles>();
  particles->box = {0.1, 0.1};
  particles->addClass({"glass", d, test::kDensity, false});
  particles->add(0, Eigen::Vector3d(0.05, 0.05, 0.0));
  auto fluid = std::make_shared<FluidProfile>();  // water at rest from z = -3 m to 0.1 m
  fluid->grid = Grid1D::uniform(-3.0, 0.1, 310);
  fluid->velocity.assign(fluid->grid.cells(), 0.0);
  ParamSet params = forcesParams();
  params.set("hindrance", hindrance);
  params.set("imposed_solid_fraction", phi);
  params.set("resample_period", resample_period);
  const auto forces = connectedForces(params, particles, fluid, context);
  // Soft enough that a contact would last several steps of dt (the law calibrates its damping for the step).
  auto law = test::springDashpot(0.5, 0.4, 1.0e3);
  law->prepare(*particles);
  DemEngine engine(*particles, law, test::settingsWithGravity(Eigen::Vector3d(0.0, 0.0, -kG), 0.3 * d));
  engine.initialize();
  context.setCall(dt, dt);
  for (std::int64_t step = 1; step <= 15000; ++step) {
    forces->execute(context);
    engine.step(dt, step);
  }
  EXPECT_GT(particles->position(2, 0), -3.0 + d) << "the sphere left the fluid";
  return -particles->velocity(2, 0);
}

TEST(Settling, TerminalVelocityOfGlassSpheres) {
  for (const double d : {6.0e-3, 4.0e-3, 3.0e-3}) {
    const double expected = terminalVelocity(d, 0.0);
    EXPECT_NEAR(settle(d, "local", 0.0), expected, 5e-3 * expected) << "d = " << d;
  }
}

// Sampled every 10 steps, the drag factor of a settling sphere follows its
// speed: at the terminal velocity the sample is that of the steady state. (A
// factor kept from rest is the viscous one, under which a 4 mm sphere would
// fall 30x faster: 12.9 against 0.435 m/s.)
TEST(Settling, TerminalVelocityWithASampleEveryTenSteps) {
  const double d = 4.0e-3, expected = terminalVelocity(d, 0.0);
  EXPECT_NEAR(settle(d, "local", 0.0, 1.0e-3), expected, 5e-3 * expected);
}

TEST(Settling, HinderedByAnImposedSolidFraction) {
  const double d = 3.0e-3, phi = 0.3;
  const double expected = terminalVelocity(d, phi);
  EXPECT_LT(expected, 0.6 * terminalVelocity(d, 0.0));  // hindrance matters here
  EXPECT_NEAR(settle(d, "imposed", phi), expected, 5e-3 * expected);
}

// Drag of the closure's formula (a = 0.4, b = 24.4, no hindrance) on a sphere at rest in a fluid at speed u.
double dragAtRest(double d, double u) {
  return 0.5 * kRhoF * std::numbers::pi * d * d / 4.0 * (0.4 * u * u + 24.4 * kNu * u / d);
}

// Volume of a sphere of radius r centred at 0 between heights a and b (clipped to the sphere).
double sliceVolume(double r, double a, double b) {
  const auto below = [r](double z) {
    z = std::clamp(z, -r, r);
    return std::numbers::pi * (r * r * (z + r) - (z * z * z + r * r * r) / 3.0);
  };
  return below(b) - below(a);
}

// A mobile 6 mm sphere at (x, 0.05, z) and, with `with_fixed`, a fixed one at (x + 0.05, 0.05, z), in a 0.1 m box.
std::shared_ptr<Particles> sixMillimetreSpheres(double x, double z, bool with_fixed) {
  auto particles = std::make_shared<Particles>();
  particles->box = {0.1, 0.1};
  particles->addClass({"mobile", 6.0e-3, test::kDensity, false});
  particles->addClass({"fixed", 6.0e-3, test::kDensity, true});
  particles->add(0, Eigen::Vector3d(x, 0.05, z));
  if (with_fixed) particles->add(1, Eigen::Vector3d(x + 0.05, 0.05, z));
  return particles;
}

// One step of 1e-4 s of fluid_forces with `params` on `particles` in `fluid`.
struct OneForcesStep {
  static constexpr double dt = 1.0e-4;
  test::NodeContext node_context{dt};
  std::unique_ptr<plugins::FluidForces> forces;

  OneForcesStep(const ParamSet& params, std::shared_ptr<Particles> particles, std::shared_ptr<FluidProfile> fluid) {
    RunContext& context = node_context.get();
    forces = connectedForces(params, std::move(particles), std::move(fluid), context);
    context.setCall(dt, dt);
    forces->execute(context);
  }
  const DragExchange& exchange() const { return dynamic_cast<const DragExchange&>(*forces->output("exchange")); }
};

struct SampledDrag {
  double mobile, fixed;                     // drag on each sphere (N)
  std::vector<double> exchanged, implicit;  // per cell: x-momentum per unit time (N) and beta (kg/s) in the exchange
};

// A mobile and a fixed 6 mm sphere at rest, both centred 0.1 mm below a cell face,
// in a fluid whose velocity is 0.1 (k + 1) m/s in cell k of 3 mm.
SampledDrag sampledDrag(const std::string& sampling) {
  auto particles = sixMillimetreSpheres(0.02, 0.0119, true);
  auto fluid = std::make_shared<FluidProfile>();
  fluid->grid = Grid1D::uniform(0.0, 0.03, 10);
  for (std::size_t k = 0; k < fluid->grid.cells(); ++k) fluid->velocity.push_back(0.1 * static_cast<double>(k + 1));
  ParamSet params = forcesParams();
  params.set("hindrance", std::string("imposed"));  // phi_p = 0: the drag depends on the fluid velocity only
  params.set("sampling", sampling);
  const OneForcesStep step(params, particles, fluid);
  SampledDrag drag{particles->fluid_drag(0, 0), particles->fluid_drag(0, 1), {}, {}};
  for (const double momentum : step.exchange().momentum) drag.exchanged.push_back(momentum / step.dt);
  for (const double beta : step.exchange().drag_coefficient) drag.implicit.push_back(beta / step.dt);
  return drag;
}

TEST(Sampling, SphereAverageAndCentreCellGiveTheirClosedForms) {
  const double d = 6.0e-3, r = 0.5 * d, centre = 0.0119;
  double average = 0.0;  // the volume average of the steps over the sphere
  for (int k = 0; k < 10; ++k)
    average += 0.1 * (k + 1) * sliceVolume(r, 3e-3 * k - centre, 3e-3 * (k + 1) - centre);
  average /= 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double at_centre = 0.1 * 4;  // cell 3 holds z = 11.9 mm
  ASSERT_GT(std::abs(average / at_centre - 1.0), 0.1);  // the two samplings differ here
  const SampledDrag averaged = sampledDrag("sphere_average"), centred = sampledDrag("centre_cell");
  EXPECT_NEAR(averaged.mobile, dragAtRest(d, average), 1e-12 * dragAtRest(d, average));
  EXPECT_NEAR(centred.mobile, dragAtRest(d, at_centre), 1e-12 * dragAtRest(d, at_centre));
  EXPECT_NEAR(centred.fixed, centred.mobile, 1e-12 * centred.mobile);  // fixed spheres are dragged too
  // sphere_average: the exchange spreads each sphere's drag over cells 2-4 by the cap volumes.
  for (std::size_t k = 0; k < averaged.exchanged.size(); ++k) {
    const double bottom = 3e-3 * static_cast<double>(k) - centre;
    const double share = sliceVolume(r, bottom, bottom + 3e-3) / (4.0 / 3.0 * std::numbers::pi * r * r * r);
    EXPECT_NEAR(averaged.exchanged[k], 2.0 * share * averaged.mobile, 1e-12 * averaged.mobile) << "cell " << k;
  }
  // centre_cell: all of it, and all of its implicit coefficient, in cell 3.
  const double beta = centred.mobile / at_centre;
  for (std::size_t k = 0; k < centred.exchanged.size(); ++k) {
    EXPECT_NEAR(centred.exchanged[k], k == 3 ? 2.0 * centred.mobile : 0.0, 1e-12 * centred.mobile) << "cell " << k;
    EXPECT_NEAR(centred.implicit[k], k == 3 ? 2.0 * beta : 0.0, 1e-12 * beta) << "cell " << k;
  }
}

// The solid fraction of one 6 mm sphere centred at z = 10.2 mm, on cells of 1 mm in a 0.1 m box.
std::vector<double> solidFractionOfOneSphere(const std::string& slices) {
  auto fluid = std::make_shared<FluidProfile>();
  fluid->grid = Grid1D::uniform(0.0, 0.03, 30);
  fluid->velocity.assign(fluid->grid.cells(), 0.0);
  ParamSet params = forcesParams();
  params.set("sampling", std::string("centre_cell"));
  params.set("sphere_slices", slices);
  return OneForcesStep(params, sixMillimetreSpheres(0.05, 0.0102, false), fluid).exchange().solid_fraction;
}

// `mirrored_in_cell` against YADE 2023.02a's HydroForceEngine.averageProfile on the same sphere and
// grid (its phiPart, printed to 6 decimals): the slices of a sphere at 10.8 mm, the centre mirrored
// about that of its cell (10.5 mm). The exact slices differ from YADE's by up to 5e-4.
TEST(Sampling, MirroredSlicesGiveYadesSolidFraction) {
  const std::vector<double> yade = {3.7e-05, 0.001139, 0.00227, 0.002773, 0.002647, 0.001893, 0.00055};  // cells 7-13
  const std::vector<double> mirrored = solidFractionOfOneSphere("mirrored_in_cell");
  const std::vector<double> exact = solidFractionOfOneSphere("exact");
  const double cell_volume = 0.1 * 0.1 * 1.0e-3, r = 3.0e-3;
  for (std::size_t k = 0; k < mirrored.size(); ++k) {
    const double bottom = 1.0e-3 * static_cast<double>(k);
    EXPECT_NEAR(exact[k], sliceVolume(r, bottom - 0.0102, bottom + 1.0e-3 - 0.0102) / cell_volume, 1e-12);
    const double expected = k >= 7 && k <= 13 ? yade[k - 7] : 0.0;
    EXPECT_NEAR(mirrored[k], expected, 5.0e-7) << "cell " << k;
  }
}

// A mobile 6 mm sphere at rest in a uniform 0.5 m/s stream, sampled every 5
// steps of 1e-4 s; after the first step it is set moving at 0.2 m/s (no DEM).
// Steps 1-4 drag it by the sampled factor beta(0.5) times 0.5 - 0.2, the
// resample at step 5 by beta(0.3) times 0.3 (a factor taken at every step
// differs by 38 %); the momentum reaches the exchange at the end of the sample,
// held back until then, to 1e-12.
TEST(Resampling, BetweenSamplesTheDragTakesTheSampledFactorAndTheStepsVelocity) {
  const double dt = 1.0e-4, d = 6.0e-3;
  test::NodeContext node_context(dt);
  RunContext& context = node_context.get();
  auto particles = sixMillimetreSpheres(0.05, 0.02, false);
  auto fluid = std::make_shared<FluidProfile>();
  fluid->grid = Grid1D::uniform(0.0, 0.05, 50);
  fluid->velocity.assign(fluid->grid.cells(), 0.5);
  ParamSet params = forcesParams();
  params.set("hindrance", std::string("imposed"));
  params.set("resample_period", 5.0 * dt);
  const auto forces = connectedForces(params, particles, fluid, context);
  const auto& exchange = dynamic_cast<const DragExchange&>(*forces->output("exchange"));
  const auto exchanged = [&] {
    double sum = 0.0;
    for (const double momentum : exchange.momentum) sum += momentum;
    return sum;
  };
  context.setCall(dt, dt);
  const double beta_at_rest = dragAtRest(d, 0.5) / 0.5, beta_moving = dragAtRest(d, 0.3) / 0.3;
  ASSERT_GT(beta_at_rest / beta_moving, 1.3);
  forces->execute(context);
  EXPECT_NEAR(particles->fluid_drag(0, 0), dragAtRest(d, 0.5), 1e-12 * dragAtRest(d, 0.5));
  particles->velocity(0, 0) = 0.2;
  for (int step = 1; step < 4; ++step) forces->execute(context);
  const double sampled = beta_at_rest * 0.3;
  EXPECT_NEAR(particles->fluid_drag(0, 0), sampled, 1e-12 * sampled);
  const double held = (dragAtRest(d, 0.5) + 3.0 * sampled) * dt;
  EXPECT_EQ(exchanged(), 0.0) << "nothing reaches the fluid before the sample ends";
  EXPECT_NEAR(exchange.held_back, held, 1e-12 * held);
  forces->execute(context);
  EXPECT_NEAR(exchanged(), held + sampled * dt, 1e-12 * held);
  EXPECT_EQ(exchange.held_back, 0.0);
  forces->execute(context);
  EXPECT_NEAR(particles->fluid_drag(0, 0), dragAtRest(d, 0.3), 1e-12 * dragAtRest(d, 0.3));
}

// 1,203 spheres of 6 and 3 mm (some fixed, some straddling the free surface at
// 50 mm, some above it) at random places and velocities in a uniform 0.5 m/s
// stream, phi imposed at 0.3, bed-normal buoyancy on a 10 % slope, sampled every
// 4 steps; each step gives new velocities, on 2 threads. The one-pass force
// loop must give every sphere what the scalar formula written out here gives,
// f = beta(|u e_x - v_sample|) (u e_x - v_step) plus rho_f V |g| cos(a) e_z for a
// wet sphere and nothing for a dry one, to 1e-12 of the force's scale, with
// the ledger's held and given momentum equal to the sums of those forces; at a
// step where the fluid owes the grains a correction, the spheres' extra
// streamwise drag adds up to it (to 1e-12), none of it negative and none of it
// held for the fluid. Fails (tried): the correction held for the fluid, the
// second thread's block left out of the ledger, v_z in place of v_y in the drag.
TEST(FusedForcePass, EverySphereGetsTheScalarFormulaAndTheLedgerItsSums) {
  const double dt = 1.0e-4, top = 0.05, u = 0.5, phi = 0.3, slope = 0.1;
  test::NodeContext node_context(dt);
  RunContext& context = node_context.get();
  auto particles = std::make_shared<Particles>();
  particles->box = {0.03, 0.03};
  particles->addClass({"large", 6.0e-3, test::kDensity, false});
  particles->addClass({"small", 3.0e-3, test::kDensity, false});
  particles->addClass({"bottom", 3.0e-3, test::kDensity, true});
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-0.3, 0.3);
  for (int i = 0; i < 1203; ++i)
    particles->add(i % 3, Eigen::Vector3d(0.03 * unit(random), 0.03 * unit(random), 0.06 * unit(random)));
  const auto new_velocities = [&] {
    for (std::size_t i = 0; i < particles->size(); ++i)
      particles->velocity.col(static_cast<Eigen::Index>(i)) = Eigen::Vector3d(speed(random), speed(random), speed(random));
  };
  auto fluid = std::make_shared<FluidProfile>();
  fluid->grid = Grid1D::uniform(0.0, top, 25);
  fluid->velocity.assign(fluid->grid.cells(), u);
  ParamSet params = forcesParams();
  params.set("hindrance", std::string("imposed"));
  params.set("imposed_solid_fraction", phi);
  params.set("buoyancy", std::string("bed_normal"));
  params.set("slope", slope);
  params.set("resample_period", 4.0 * dt);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  const auto forces = connectedForces(params, particles, fluid, context);
  auto& exchange = const_cast<DragExchange&>(dynamic_cast<const DragExchange&>(*forces->output("exchange")));
  context.setCall(dt, dt);

  const FluidProperties water{kRhoF, kNu};
  const double buoyancy = kRhoF * kG * std::cos(std::atan(slope));
  std::vector<double> beta(particles->size()), volume(particles->size());
  double held = 0.0, given = 0.0;
  std::size_t wet = 0;
  new_velocities();
  for (int step = 0; step < 3; ++step) {
    const bool owing = step == 2;
    if (owing)
      for (std::size_t k = 0; k < exchange.correction.size(); ++k) exchange.correction[k] = 1.0e-7 * double(k + 1);
    double owed = 0.0;
    for (std::size_t k = 0; k < exchange.correction.size(); ++k)
      if (exchange.solid_fraction.size() == exchange.correction.size() && exchange.solid_fraction[k] > 0.0)
        owed += exchange.correction[k];
    particles->external_force.setZero();
    forces->execute(context);
    double extra = 0.0;
    for (std::size_t i = 0; i < particles->size(); ++i) {
      const auto c = static_cast<Eigen::Index>(i);
      const Eigen::Vector3d relative = Eigen::Vector3d(u, 0.0, 0.0) - particles->velocity.col(c);
      if (step == 0) {
        const bool in_fluid = particles->position(2, c) - particles->radius[i] < top;
        wet += in_fluid ? 1 : 0;
        const double d = 2.0 * particles->radius[i];
        beta[i] = in_fluid ? dallavalle()->dragFactor(relative.norm(), d, phi, water) : 0.0;
        volume[i] = in_fluid ? std::numbers::pi * d * d * d / 6.0 : 0.0;
      }
      const Eigen::Vector3d drag = beta[i] * relative;
      const Eigen::Vector3d expected = drag + Eigen::Vector3d(0.0, 0.0, buoyancy * volume[i]);
      const Eigen::Vector3d got = particles->external_force.col(c);
      const double scale = 1e-12 * expected.norm() + 1e-300;
      EXPECT_NEAR(got.y(), expected.y(), scale) << "sphere " << i << ", step " << step;
      EXPECT_NEAR(got.z(), expected.z(), scale) << "sphere " << i << ", step " << step;
      EXPECT_NEAR(particles->fluid_drag(2, c), drag.z(), scale) << "sphere " << i << ", step " << step;
      const double extra_x = got.x() - expected.x();
      if (!owing) {
        EXPECT_NEAR(extra_x, 0.0, scale) << "sphere " << i << ", step " << step;
      }
      EXPECT_GE(extra_x, -scale) << "sphere " << i << ", step " << step;
      extra += extra_x;
      held += drag.x() * dt;
      given += got.x() * dt;
    }
    if (owing) {
      ASSERT_GT(owed, 0.0);
      EXPECT_NEAR(extra * dt, owed, 1e-12 * owed) << "the correction the grains were owed";
    }
    EXPECT_NEAR(exchange.held_back, held, 1e-12 * std::abs(held)) << "step " << step;
    EXPECT_NEAR(exchange.given_total, given, 1e-12 * std::abs(given)) << "step " << step;
    new_velocities();
  }
  EXPECT_GT(wet, 900u);
  EXPECT_LT(wet, 1203u) << "some spheres must be dry";
  omp_set_num_threads(threads);
}

struct EddyDrag {
  Eigen::Vector3d mobile, fixed;
  double exchanged;  // x-momentum per unit time in the exchange (N)
};

// Both spheres at rest at z = 20 mm in a 0.5 m/s stream under R_xz = 1 Pa, after `steps` steps of dt.
EddyDrag eddyDrag(bool fluctuating, int steps, double dt) {
  test::NodeContext node_context(dt);
  RunContext& context = node_context.get();
  auto particles = sixMillimetreSpheres(0.02, 0.02, true);
  auto fluid = std::make_shared<FluidProfile>();
  fluid->grid = Grid1D::uniform(0.0, 0.05, 50);
  fluid->velocity.assign(fluid->grid.cells(), 0.5);
  fluid->reynolds_stress.assign(fluid->grid.cells() + 1, 1.0);
  ParamSet params = forcesParams();
  params.set("hindrance", std::string("imposed"));
  if (fluctuating) params.setReference("fluctuation", "eddies", std::make_shared<plugins::YadeRandomWalk>(walkParams()));
  const auto forces = connectedForces(params, particles, fluid, context);
  context.setCall(dt, dt);
  for (int step = 0; step < steps; ++step) {
    context.advanceTo(step);
    particles->fluid_drag.setZero();
    forces->execute(context);
  }
  const auto& exchange = dynamic_cast<const DragExchange&>(*forces->output("exchange"));
  double exchanged = 0.0;
  for (const double momentum : exchange.momentum) exchanged += momentum;
  return {particles->fluid_drag.col(0), particles->fluid_drag.col(1), exchanged / (dt * steps)};
}

TEST(Fluctuation, TheGrainIsDraggedByItsEddyUntilItExpires) {
  const double dt = 1.0e-3;
  const plugins::YadeRandomWalk walk(walkParams());
  const VelocityFluctuation::Site site{0.02, 0.05, 1.0};
  const FluidProperties water{kRhoF, kNu};
  const auto drag_of = [&](const Eigen::Vector3d& fluid_velocity) {
    return dallavalle()->dragFactor(fluid_velocity.norm(), 6.0e-3, 0.0, water) * fluid_velocity;
  };
  const auto first = walk.draw(site, water, eddyNormals(0, 0, 0)), second = walk.draw(site, water, eddyNormals(0, 0, 1));
  const auto steps_in_first = static_cast<int>(std::ceil(first.lifetime / dt));  // steps 0 .. n - 1 see the first eddy
  ASSERT_GT(steps_in_first, 10);
  const Eigen::Vector3d mean(0.5, 0.0, 0.0);
  const EddyDrag during = eddyDrag(true, steps_in_first, dt), after = eddyDrag(true, steps_in_first + 1, dt);
  const Eigen::Vector3d expected = drag_of(mean + first.velocity), next = drag_of(mean + second.velocity);
  EXPECT_LT((during.mobile - expected).norm(), 1e-12 * expected.norm());
  EXPECT_LT((after.mobile - next).norm(), 1e-12 * next.norm());
  EXPECT_LT((during.fixed - drag_of(mean)).norm(), 1e-12 * drag_of(mean).norm()) << "a fixed sphere has no eddy";
  EXPECT_NEAR(during.exchanged, expected.x() + drag_of(mean).x(), 1e-9 * expected.norm())
      << "only the streamwise drag goes to the fluid";
  const EddyDrag plain = eddyDrag(false, 3, dt);
  EXPECT_LT((plain.mobile - drag_of(mean)).norm(), 1e-12 * drag_of(mean).norm());
}

// A column of the slice profile of `particles` on slices of thickness h from z_bottom to z_top.
std::vector<double> sliceColumn(std::shared_ptr<Particles> particles, double h, double bottom, double top,
                                const std::string& column = "phi") {
  test::NodeContext node_context;
  RunContext& context = node_context.get();
  ParamSet params;
  params.set("slice_thickness", h);
  params.set("z_bottom", bottom);
  params.set("z_top", top);
  params.set("average_start", 0.0);
  params.set("group", std::string("/profiles"));
  plugins::VolumeSlices slices(params);
  slices.connectInput("particles", particles);
  slices.initialize(context);
  slices.execute(context);
  auto profiles = std::dynamic_pointer_cast<Profiles>(slices.output("profiles"));
  return profiles->find(column)->values;
}

TEST(SliceAverager, ExactSolidFractionOfALattice) {
  // Layers of 5 x 5 spheres of radius r, centred in slices of thickness 2 r:
  // phi = 25 (4/3 pi r^3) / (L^2 2 r) in each slice holding a layer.
  auto particles = std::make_shared<Particles>();
  const double r = 1.5e-3, length = 0.015;
  particles->box = {length, length};
  particles->addClass({"s", 2 * r, test::kDensity, false});
  for (int layer = 0; layer < 3; ++layer)
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) particles->add(0, Eigen::Vector3d((i + 0.5) * 3e-3, (j + 0.5) * 3e-3, (2 * layer + 1) * r));
  const auto phi = sliceColumn(particles, 2 * r, 0.0, 8 * r);
  const double expected = 25.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r / (length * length * 2 * r);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(phi[static_cast<std::size_t>(k)], expected, 1e-12 * expected);
  EXPECT_EQ(phi[3], 0.0);
}

TEST(SliceAverager, IntegralOfPhiIsTheParticleVolume) {
  std::mt19937_64 generator(9);
  auto particles = std::make_shared<Particles>();
  particles->box = {0.02, 0.03};
  const int small = particles->addClass({"small", 3e-3, test::kDensity, false});
  const int large = particles->addClass({"large", 6e-3, test::kDensity, false});
  double volume = 0.0, drag = 0.0;
  for (int n = 0; n < 300; ++n) {
    const int c = n % 3 == 0 ? large : small;
    // x and y also outside [0, L): spheres across the periodic boundaries
    particles->add(c, Eigen::Vector3d(0.03 * uniform01(generator) - 0.005, 0.04 * uniform01(generator) - 0.005,
                                      0.004 + 0.05 * uniform01(generator)));
    volume += particles->classes[static_cast<std::size_t>(c)].volume();
    particles->fluid_drag(0, n) = 1e-4 * (1.0 + uniform01(generator));
    drag += particles->fluid_drag(0, n);
  }
  const double h = 7.3e-4;  // no relation to the diameters: slice edges cut the spheres anywhere
  double integral = 0.0, drag_integral = 0.0;
  for (const double value : sliceColumn(particles, h, 0.0, 0.06)) integral += value * h * particles->box.area();
  for (const double value : sliceColumn(particles, h, 0.0, 0.06, "drag_x"))
    drag_integral += value * h * particles->box.area();
  EXPECT_NEAR(integral, volume, 1e-12 * volume);
  EXPECT_NEAR(drag_integral, drag, 1e-12 * drag);  // n<f_x> integrates to the total drag
}

// A 2 mm laminar film solved once, after a spin-up of `spinup` s: its surface velocity.
double filmSurfaceVelocityAfterOneSolve(double spinup) {
  test::TempDir dir;
  const std::string text = R"(format: bedload-workflow/1
components:
  mixing: {kind: turbulence_model, type: prandtl, params: {kappa: 0.0}}
  fluid: {kind: stage, type: fluid_1d, params: {turbulence: mixing, bottom: 0.0, free_surface: 2.0e-3, n_cells: 40,
          slope: 0.1, fluid_time_step: 1.0e-2, held_bed_spinup: )" + std::to_string(spinup) + R"(}}
schedule:
  - {every: 1, run: [fluid]}
run: {time_step: 1.0e-2, end_time: 1.0e-2}
)";
  const auto run = test::runWorkflowText(dir, text, {plugins::registerStageFluid1D, plugins::registerMixingLengthModels});
  EXPECT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  return run.result.summary.at("surface_velocity").get<double>();
}

TEST(HeldBedSpinup, ALaminarFilmReachesItsSteadyProfileAtTheFirstSolve) {
  const double h = 2.0e-3, steady = kG * std::sin(std::atan(0.1)) * h * h / (2.0 * kNu);
  EXPECT_NEAR(filmSurfaceVelocityAfterOneSolve(40.0) / steady, 1.0, 1e-6);
  EXPECT_LT(filmSurfaceVelocityAfterOneSolve(1.0) / steady, 0.5);  // the film's time h^2 / nu is 4 s
  EXPECT_LT(filmSurfaceVelocityAfterOneSolve(0.0) / steady, 0.01);
}

// (held-bed spin-up in s, resample period in s): a sample of 12 steps does not
// divide the 40 steps between solves, so the fluid often solves inside one.
class Ledger : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(Ledger, BalancesAtEveryCouplingStep) {
  test::TempDir dir;
  const std::string text = R"(format: bedload-workflow/1
physics: {slope: 0.1}
components:
  contacts: {kind: contact_law, type: linear_spring_dashpot}
  drag: {kind: drag_closure, type: dallavalle_richardson_zaki}
  mixing: {kind: turbulence_model, type: li_sawamoto}
  bed: {kind: stage, type: granular_bed, params: {n_small_layers: 0.0, n_large_layers: 3.0, domain_length_x: 0.03, domain_length_y: 0.03}}
  forces: {kind: stage, type: fluid_forces, params: {drag: drag, resample_period: )" + std::to_string(GetParam().second) + R"(}}
  dem: {kind: stage, type: dem, params: {contact_law: contacts}}
  fluid: {kind: stage, type: fluid_1d, params: {turbulence: mixing, bottom: 0.0, free_surface: 0.06, n_cells: 100, fluid_time_step: 1.0e-3,
          held_bed_spinup: )" + std::to_string(GetParam().first) + R"(}}
graph:
  - {from: bed.particles, to: dem.particles}
  - {from: bed.particles, to: forces.particles}
  - {from: fluid.fluid, to: forces.fluid, lag: 1}
  - {from: forces.exchange, to: fluid.exchange}
schedule:
  - {at: start, run: [bed]}
  - {every: 1, run: [forces, dem]}
  - {every: 40, run: [fluid]}
run: {time_step: 2.5e-5, end_time: 0.5}
)";
  const auto run = test::runWorkflowText(
      dir, text,
      {plugins::registerContactSpringDashpot, plugins::registerDragDallavalle, plugins::registerStageDem,
       plugins::registerStageFluid1D, plugins::registerStageFluidForces, plugins::registerGranularBed,
       plugins::registerMixingLengthModels});
  ASSERT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  EXPECT_GT(run.result.summary.at("drag_momentum_from_fluid").get<double>(), 0.0);
  EXPECT_LT(run.result.summary.at("largest_momentum_imbalance").get<double>(), 1e-11);
}

INSTANTIATE_TEST_SUITE_P(Coupling, Ledger,
                         ::testing::Values(std::pair{0.0, 0.0}, std::pair{0.5, 0.0}, std::pair{0.0, 3.0e-4}));

}  // namespace
}  // namespace bedload
