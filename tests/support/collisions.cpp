#include "support/collisions.hpp"

#include <gtest/gtest.h>

#include "bedload/core/params.hpp"

#include "contact_hertz_mindlin/hertz_mindlin.hpp"
#include "contact_spring_dashpot/linear_spring_dashpot.hpp"
#include "stage_binary_collision/collision_probe.hpp"
#include "stage_binary_collision/sphere_pair.hpp"
#include "stage_dem/dem_stage.hpp"
#include "support/runs.hpp"

namespace bedload::test {

namespace {

std::string number(double value) { return formatValue(ParamValue(value)); }

std::string collisionWorkflow(const CollisionSetup& s) {
  return "format: bedload-workflow/1\nphysics: {gravity: 0.0}\ncomponents:\n"
         "  contacts: {kind: contact_law, type: " + s.law + ", params: {" + s.law_params + "}}\n"
         "  pair: {kind: stage, type: sphere_pair, params: {partner: " + s.partner +
         ", impact_velocity: " + number(s.impact_velocity) + ", impact_angle_deg: " + number(s.angle_deg) + "}}\n"
         "  dem: {kind: stage, type: dem, params: {contact_law: contacts, time_step_fraction: " +
         number(s.time_step_fraction) + ", impact_velocity: " + number(s.impact_velocity) + "}}\n"
         "  probe: {kind: post_processor, type: collision_probe}\n"
         "graph:\n  - {from: pair.particles, to: dem.particles}\n  - {from: dem.particles, to: probe.particles}\n"
         "schedule:\n  - {at: start, run: [pair]}\n  - {every: 1, run: [dem, probe]}\n"
         "run: {time_step: auto, end_time: " + number(s.end_time) + "}\n";
}

}  // namespace

Collision collide(const CollisionSetup& setup) {
  TempDir dir;
  const auto run = runWorkflowText(dir, collisionWorkflow(setup),
                                   {plugins::registerContactSpringDashpot, plugins::registerContactHertzMindlin,
                                    plugins::registerStageDem, plugins::registerSpherePair,
                                    plugins::registerCollisionProbe});
  EXPECT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  const auto& s = run.result.summary;
  return {s.at("measured_restitution").get<double>(),      s.at("contact_duration").get<double>(),
          s.at("contact_time").get<double>(),              s.at("rebound_angular_velocity").get<double>(),
          s.at("rebound_tangential_velocity").get<double>(), s.at("max_overlap").get<double>(),
          s.value("rebound_tangential_ratio", 0.0)};
}

}  // namespace bedload::test
