// sphere_pair (stage): the binary-collision scene. Sphere 0 (diameter d,
// density rho_p) meets a partner -- an equal mobile sphere at rest, an equal
// fixed sphere, or a flat wall -- along the vertical line of centres, with
// speed V at `impact_angle_deg` from that line:
//     v_0 = V (sin t, 0, -cos t),  partner below sphere 0.
// With `initial_gap: 0` (default) the spheres touch at t = 0, so the contact
// starts exactly on a step and the collision is resolved to the scheme's
// order. The box is periodic with sides 20 d, far larger than the scene.
// The particles are placed when the run initialises; `execute` has nothing to do.
#pragma once

#include <memory>

#include "bedload/core/registry.hpp"
#include "bedload/data/particles.hpp"

namespace bedload::plugins {

class SpherePair : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "sphere_pair";
  static ParamDecl validParams();
  static Ports ports();
  explicit SpherePair(const ParamSet& params);

  void initialize(RunContext& context) override;
  void execute(RunContext&) override {}

 private:
  std::shared_ptr<Particles> particles_;
  std::string partner_;
  double diameter_, impact_velocity_, impact_angle_, gap_;
};

void registerSpherePair(Registrar& registrar);

}  // namespace bedload::plugins
