#include "collision_probe.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

ParamDecl CollisionProbe::validParams() {
  return ParamDecl("Measures restitution, contact duration, overlap and spin of a binary collision (no gravity)");
}

Ports CollisionProbe::ports() { return Ports().input<Particles>("particles", "sphere 0 and its partner"); }

// The index of the sphere with this id (the DEM may reorder the spheres).
Eigen::Index CollisionProbe::indexOf(std::int64_t id) const {
  const auto& ids = particles_->id;
  return static_cast<Eigen::Index>(std::find(ids.begin(), ids.end(), id) - ids.begin());
}

CollisionProbe::Geometry CollisionProbe::measure() const {
  const Particles& p = *particles_;
  const Eigen::Index a = indexOf(0);
  const Eigen::Vector3d x0 = p.position.col(a);
  const double r0 = p.radius[static_cast<std::size_t>(a)];
  if (p.size() >= 2) {
    const Eigen::Index b = indexOf(1);
    const Eigen::Vector3d branch = p.position.col(b) - x0;
    const double distance = branch.norm();
    return {branch / distance, r0 + p.radius[static_cast<std::size_t>(b)] - distance,
            p.velocity.col(a) - p.velocity.col(b)};
  }
  const Wall& wall = p.walls.at(0);
  return {-wall.normal, r0 - (x0 - wall.point).dot(wall.normal), p.velocity.col(a)};
}

void CollisionProbe::initialize(RunContext& context) {
  particles_ = &input<Particles>("particles");
  const Geometry geometry = measure();
  contact_normal_ = geometry.normal;
  approach_speed_ = geometry.relative_velocity.dot(geometry.normal);
  impact_tangential_ = geometry.relative_velocity - approach_speed_ * geometry.normal;
  previous_overlap_ = geometry.overlap;
  previous_time_ = context.time();
  if (geometry.overlap >= 0.0 && approach_speed_ > 0.0) start_time_ = context.time();
}

void CollisionProbe::execute(RunContext& context) {
  const double time = context.callEnd();
  const Geometry geometry = measure();
  max_overlap_ = std::max(max_overlap_, geometry.overlap);
  if (!start_time_ && geometry.overlap > 0.0)
    start_time_ = previous_time_ + (time - previous_time_) * (-previous_overlap_) / (geometry.overlap - previous_overlap_);
  previous_overlap_ = geometry.overlap;
  previous_time_ = time;
  if (!start_time_ || end_time_) return;
  const double normal_force = -particles_->force.col(indexOf(0)).dot(geometry.normal);
  if (normal_force > 0.0) {
    before_last_force_ = last_force_;
    last_force_ = normal_force;
    last_force_time_ = time;
    contact_normal_ = geometry.normal;
    return;
  }
  if (last_force_ <= 0.0) return;
  const double step = context.nodeTimeStep();
  const double slope = (last_force_ - before_last_force_) / step;
  const double extrapolated = slope < 0.0 ? last_force_time_ - last_force_ / slope : time;
  end_time_ = std::clamp(extrapolated, last_force_time_, time);
}

void CollisionProbe::finalize(RunContext& context) {
  auto& summary = context.summary();
  const Geometry geometry = measure();
  const Eigen::Vector3d tangential =
      geometry.relative_velocity - geometry.relative_velocity.dot(contact_normal_) * contact_normal_;
  summary["impact_normal_velocity"] = approach_speed_;
  summary["max_overlap"] = max_overlap_;
  summary["rebound_angular_velocity"] = particles_->angular_velocity.col(indexOf(0)).norm();
  summary["rebound_tangential_velocity"] = tangential.norm();
  if (const double impact = impact_tangential_.squaredNorm(); impact > 0.0)
    summary["rebound_tangential_ratio"] = tangential.dot(impact_tangential_) / impact;
  if (!end_time_) {
    log().warn("the collision did not end within the run: no restitution or duration measured");
    return;
  }
  summary["measured_restitution"] = -geometry.relative_velocity.dot(contact_normal_) / approach_speed_;
  summary["contact_duration"] = *end_time_ - *start_time_;
}

namespace {

// Optional times are stored as NaN when unset.
double orNan(const std::optional<double>& value) { return value.value_or(std::numeric_limits<double>::quiet_NaN()); }
std::optional<double> unlessNan(double value) { return std::isnan(value) ? std::nullopt : std::optional<double>(value); }

Eigen::Vector3d vectorOf(const StateReader& in, const std::string& name) {
  in.expectLength(name, "vector components", 3);
  std::vector<double> values;
  in.get(name, values);
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

}  // namespace

void CollisionProbe::saveState(const StateWriter& out) const {
  for (const auto& [name, value] : {std::pair{"approach_speed", approach_speed_}, std::pair{"max_overlap", max_overlap_},
                                    std::pair{"previous_overlap", previous_overlap_}, std::pair{"previous_time", previous_time_},
                                    std::pair{"last_force", last_force_}, std::pair{"before_last_force", before_last_force_},
                                    std::pair{"last_force_time", last_force_time_}, std::pair{"start_time", orNan(start_time_)},
                                    std::pair{"end_time", orNan(end_time_)}})
    out.put(name, value);
  out.put("contact_normal", std::vector<double>(contact_normal_.data(), contact_normal_.data() + 3));
  out.put("impact_tangential", std::vector<double>(impact_tangential_.data(), impact_tangential_.data() + 3));
}

void CollisionProbe::restoreState(const StateReader& in, RunContext&) {
  approach_speed_ = in.getDouble("approach_speed");
  max_overlap_ = in.getDouble("max_overlap");
  previous_overlap_ = in.getDouble("previous_overlap");
  previous_time_ = in.getDouble("previous_time");
  last_force_ = in.getDouble("last_force");
  before_last_force_ = in.getDouble("before_last_force");
  last_force_time_ = in.getDouble("last_force_time");
  start_time_ = unlessNan(in.getDouble("start_time"));
  end_time_ = unlessNan(in.getDouble("end_time"));
  contact_normal_ = vectorOf(in, "contact_normal");
  // Checkpoints before the tangential ratio have no impact velocity: head-on, as the ratio is then unset.
  impact_tangential_ = in.has("impact_tangential") ? vectorOf(in, "impact_tangential") : Eigen::Vector3d::Zero();
}

void registerCollisionProbe(Registrar& registrar) { registerType<CollisionProbe>(registrar); }

}  // namespace bedload::plugins
