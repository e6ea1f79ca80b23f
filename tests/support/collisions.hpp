// Binary collisions run through the shipped stages (sphere_pair, dem,
// collision_probe), for the contact-law tests.
#pragma once

#include <string>

namespace bedload::test {

struct Collision {
  double restitution, duration, contact_time, angular_velocity, tangential_velocity, max_overlap;
  double tangential_ratio;  // signed rebound over impact tangential velocity (0 head-on)
};

struct CollisionSetup {
  std::string law = "linear_spring_dashpot";
  std::string law_params;          // YAML flow-map entries, e.g. "restitution: 0.5, friction: 0.4"
  std::string partner = "sphere";  // sphere, fixed_sphere or wall
  double impact_velocity = 0.5;    // m/s, also the dem stage's `impact_velocity`
  double angle_deg = 0.0;
  double time_step_fraction = 0.01;
  double end_time = 1.0e-3;
};

// Runs the collision; fails the calling test if the run does not complete.
Collision collide(const CollisionSetup& setup);

}  // namespace bedload::test
