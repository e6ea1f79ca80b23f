// collision_probe (post_processor): measures the collision of sphere id 0 with
// its partner (sphere id 1, or wall 0) in a scene without gravity, every step.
//   measured_restitution     = -(v_rel . n) after / (v_rel . n) before (centre velocities)
//   contact_duration         = from the first overlap (overlap interpolated linearly
//                              between steps) to the end of the contact force (the
//                              normal force extrapolated linearly to zero from its
//                              last two values), so both ends are resolved below a step
//   max_overlap              = the largest overlap (m)
//   rebound_angular_velocity = |w_0| after the contact
//   rebound_tangential_velocity = tangential velocity of sphere 0 after the contact
//   rebound_tangential_ratio = that velocity along the impact's tangential velocity, over it
//                              (signed: < 0 when the contact turned it back; oblique impacts only)
#pragma once

#include <Eigen/Core>
#include <optional>

#include "bedload/core/registry.hpp"
#include "bedload/data/particles.hpp"

namespace bedload::plugins {

class CollisionProbe : public Node {
 public:
  static constexpr Kind kind = Kind::PostProcessor;
  static constexpr const char* type_name = "collision_probe";
  static ParamDecl validParams();
  static Ports ports();
  explicit CollisionProbe(const ParamSet&) {}

  void initialize(RunContext& context) override;
  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;

 private:
  struct Geometry {
    Eigen::Vector3d normal;  // from sphere 0 towards the partner
    double overlap;
    Eigen::Vector3d relative_velocity;
  };
  Geometry measure() const;
  Eigen::Index indexOf(std::int64_t id) const;

  const Particles* particles_ = nullptr;
  double approach_speed_ = 0.0, max_overlap_ = 0.0;
  double previous_overlap_ = 0.0, previous_time_ = 0.0;
  double last_force_ = 0.0, before_last_force_ = 0.0, last_force_time_ = 0.0;
  std::optional<double> start_time_, end_time_;
  Eigen::Vector3d contact_normal_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d impact_tangential_ = Eigen::Vector3d::Zero();  // tangential relative velocity before the contact
};

void registerCollisionProbe(Registrar& registrar);

}  // namespace bedload::plugins
