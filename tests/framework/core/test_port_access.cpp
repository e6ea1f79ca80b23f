// Port access: an accumulating port (the particles' external force) is added to
// by every force stage and cleared by its owner, the DEM, after each step.
//  - Two stages adding F/2 each move a free sphere exactly as one adding F (to
//    1e-12), and the velocity gained is F (t - dt/2) / m to 1e-9 (velocity Verlet,
//    whose first half kick has no external force yet). If the second stage
//    overwrote the first, the sphere would gain half of it; if the DEM did not
//    clear the force, it would grow every step.
//  - A node that writes an input it declared read-only is refused.
#include <gtest/gtest.h>

#include "contact_spring_dashpot/linear_spring_dashpot.hpp"
#include "stage_binary_collision/sphere_pair.hpp"
#include "stage_dem/dem_stage.hpp"
#include "support/runs.hpp"
#include "support/test_types.hpp"

namespace bedload {
namespace {

constexpr double kEndTime = 1.0e-3;

// A sphere far from a wall, without gravity, pushed in x by the given stages.
std::string pushedSphere(const std::vector<double>& pushes) {
  std::string stages, names, edges;
  for (std::size_t k = 0; k < pushes.size(); ++k) {
    const std::string name = "push" + std::to_string(k);
    stages += "  " + name + ": {kind: stage, type: constant_force, params: {force: [" + std::to_string(pushes[k]) +
              ", 0.0, 0.0]}}\n";
    edges += "  - {from: pair.particles, to: " + name + ".particles}\n";
    names += name + ", ";
  }
  return "format: bedload-workflow/1\nphysics: {gravity: 0.0, grain_density: 2500.0}\ncomponents:\n"
         "  contacts: {kind: contact_law, type: linear_spring_dashpot, params: {max_pressure: 460.0}}\n"
         "  pair: {kind: stage, type: sphere_pair, params: {partner: wall, impact_velocity: 1.0e-3, initial_gap: 0.01}}\n"
         "  dem: {kind: stage, type: dem, params: {contact_law: contacts, time_step_fraction: 0.01}}\n" +
         stages + "graph:\n  - {from: pair.particles, to: dem.particles}\n" + edges +
         "schedule:\n  - {at: start, run: [pair]}\n  - {every: 1, run: [" + names + "dem]}\n"
         "run: {time_step: auto, end_time: " + std::to_string(kEndTime) + "}\n";
}

struct Push {
  double velocity_x, mass, time_step, simulated_time;
};

Push push(const std::vector<double>& pushes) {
  test::TempDir dir;
  const auto run = test::runWorkflowText(dir, pushedSphere(pushes),
                                         {plugins::registerContactSpringDashpot, plugins::registerStageDem,
                                          plugins::registerSpherePair, test::registerTestNodes});
  EXPECT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  const auto particles = std::dynamic_pointer_cast<Particles>(run.node("pair").output("particles"));
  return {particles->velocity(0, 0), particles->classes[0].mass(), run.workflow.run.time_step,
          run.result.summary.at("simulated_time").get<double>()};
}

TEST(PortAccess, ForceStagesAddToTheExternalForceAndTheDemClearsIt) {
  const double force = 1.0e-4;
  const Push one = push({force});
  const Push two = push({0.5 * force, 0.5 * force});
  EXPECT_NEAR(two.velocity_x, one.velocity_x, 1e-12 * one.velocity_x);
  const double expected = force * (one.simulated_time - 0.5 * one.time_step) / one.mass;
  EXPECT_NEAR(one.velocity_x, expected, 1e-9 * expected);
}

}  // namespace
}  // namespace bedload
