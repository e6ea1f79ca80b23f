#include "linear_spring_dashpot.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "restitution.hpp"

namespace bedload::plugins {

namespace {

using Vec3 = Eigen::Vector3d;

// What the kernel needs of one touching contact.
struct ContactPoint {
  Vec3 normal;             // from i towards j (or the wall)
  double overlap;          // delta > 0
  Vec3 velocity;           // relative velocity at the contact point, end-of-step estimate
  Vec3 step_velocity;      // the same from the step's displacement
  double stiffness;        // k_n
  double effective_mass;   // m_eff
};

// Force on i, updating the tangential spring s in place.
inline Vec3 contactForce(const ContactPoint& c, double zeta, double tangential_ratio, double friction, double dt,
                         Eigen::Ref<Vec3> spring, ContactStatistics& stats) {
  const Vec3& n = c.normal;
  const double damping = 2.0 * zeta * std::sqrt(c.stiffness * c.effective_mass);
  const double normal_force = std::max(0.0, c.stiffness * c.overlap + damping * c.velocity.dot(n));

  Vec3 s = spring;
  const double length = s.norm();
  s -= s.dot(n) * n;  // keep the spring in the contact plane as the normal turns
  const double projected = s.norm();
  if (projected > 0.0) s *= length / projected;
  s += (c.step_velocity - c.step_velocity.dot(n) * n) * dt;

  const double shear_stiffness = tangential_ratio * c.stiffness;
  const double limit = friction * normal_force;
  const double shear = shear_stiffness * s.norm();
  if (shear > limit) s *= shear > 0.0 ? limit / shear : 0.0;  // sliding: the spring stays at the Coulomb limit
  spring = s;

  stats.touching += 1;
  stats.elastic_energy += 0.5 * c.stiffness * c.overlap * c.overlap + 0.5 * shear_stiffness * s.squaredNorm();
  return -normal_force * n - shear_stiffness * s;
}

void recordOverlap(ContactStatistics& stats, double overlap, double diameter, std::int32_t particle) {
  stats.max_overlap = std::max(stats.max_overlap, overlap);
  const double ratio = overlap / diameter;
  if (ratio > stats.max_overlap_ratio) {
    stats.max_overlap_ratio = ratio;
    stats.max_overlap_particle = particle;
  }
}

}  // namespace

ParamDecl LinearSpringDashpot::validParams() {
  ParamDecl decl("Linear spring-dashpot normal force (never pulling, restitution exact with the clipping) and a "
                 "tangential spring with Coulomb friction (Chassagne et al. 2020)");
  decl.addDouble("restitution", "normal restitution coefficient e_n of a binary collision").unit("1")
      .defaultValue(0.5).greaterThan(0.0).atMost(1.0);
  decl.addDouble("friction", "Coulomb friction coefficient mu_g").unit("1").defaultValue(0.4).atLeast(0.0);
  decl.addChoice("stiffness_rule", {"rigid_grain", "constant"},
                 "rigid_grain: k_n = stiffness_ratio * P_max * d_ij; constant: k_n = normal_stiffness")
      .defaultValue(std::string("rigid_grain"));
  decl.addDouble("stiffness_ratio", "k_n / (P_max d) of the rigid-grain rule").unit("1").defaultValue(1.0e4)
      .greaterThan(0.0);
  decl.addDouble("max_pressure", "P_max of the rigid-grain rule; 0 takes the scene's (bed) value").unit("Pa")
      .defaultValue(0.0).atLeast(0.0);
  decl.addDouble("normal_stiffness", "k_n of the constant rule").unit("N/m").defaultValue(1.0e4).greaterThan(0.0);
  decl.addDouble("tangential_ratio", "k_s / k_n").unit("1").defaultValue(0.5).atLeast(0.0);
  return decl;
}

LinearSpringDashpot::LinearSpringDashpot(const ParamSet& params)
    : damping_ratio_(dampingRatioForRestitution(params.getDouble("restitution"))),
      friction_(params.getDouble("friction")),
      tangential_ratio_(params.getDouble("tangential_ratio")),
      rigid_grain_rule_(params.getString("stiffness_rule") == "rigid_grain"),
      stiffness_ratio_(params.getDouble("stiffness_ratio")),
      given_max_pressure_(params.getDouble("max_pressure")) {
  if (!rigid_grain_rule_) stiffness_scale_ = params.getDouble("normal_stiffness");
}

void LinearSpringDashpot::prepare(const Particles& scene) {
  if (!rigid_grain_rule_) return;
  const double pressure = given_max_pressure_ > 0.0 ? given_max_pressure_ : scene.max_pressure;
  if (!(pressure > 0.0))
    throw std::invalid_argument("contact law '" + name() +
                                "': the rigid-grain stiffness rule needs P_max, and this scene states none; set "
                                "`max_pressure` or use `stiffness_rule: constant` with `normal_stiffness`");
  stiffness_scale_ = stiffness_ratio_ * pressure;
}

double LinearSpringDashpot::normalStiffness(double radius_i, double radius_j) const {
  if (!rigid_grain_rule_) return stiffness_scale_;
  if (std::isinf(radius_j)) return stiffness_scale_ * 4.0 * radius_i;
  return stiffness_scale_ * 4.0 * radius_i * radius_j / (radius_i + radius_j);
}

double LinearSpringDashpot::binaryContactTime(double radius_i, double mass_i, double radius_j, double mass_j) const {
  const double inverse_mass = (std::isinf(mass_i) ? 0.0 : 1.0 / mass_i) + (std::isinf(mass_j) ? 0.0 : 1.0 / mass_j);
  if (inverse_mass == 0.0) return std::numeric_limits<double>::infinity();
  const double w0 = std::sqrt(normalStiffness(radius_i, radius_j) * inverse_mass);
  return clippedCollision(damping_ratio_).duration_times_w0 / w0;
}

void LinearSpringDashpot::addPairForces(const ContactKinematics& state, ContactPairs& pairs, std::size_t begin,
                                        std::size_t end, ContactAccumulator& out) const {
  const Particles& p = state.particles;
  const auto& x = p.position;
  const double lx = p.box.length_x, ly = p.box.length_y;
  ContactStatistics stats;  // local: no cache line shared with other threads in the loop
  for (std::size_t c = begin; c < end; ++c) {
    const auto i = static_cast<Eigen::Index>(pairs.first[c]);
    const auto j = static_cast<Eigen::Index>(pairs.second[c]);
    const auto col = static_cast<Eigen::Index>(c);
    const Vec3 branch = x.col(j) - x.col(i) + Vec3(pairs.shift_x[c] * lx, pairs.shift_y[c] * ly, 0.0);
    const double ri = p.radius[static_cast<std::size_t>(i)], rj = p.radius[static_cast<std::size_t>(j)];
    const double reach = ri + rj;
    const double distance_squared = branch.squaredNorm();
    if (distance_squared > reach * reach) {  // touching (delta = 0) counts: a dashpot acts from first contact
      pairs.tangential.col(col).setZero();
      pairs.force.col(col).setZero();
      continue;
    }
    const double distance = std::sqrt(distance_squared);
    ContactPoint contact;
    contact.normal = branch / distance;
    contact.overlap = reach - distance;
    const double arm_i = ri - 0.5 * contact.overlap, arm_j = rj - 0.5 * contact.overlap;
    const auto relative = [&](const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xd& w) -> Vec3 {
      return v.col(i) - v.col(j) + (arm_i * w.col(i) + arm_j * w.col(j)).cross(contact.normal);
    };
    contact.velocity = relative(state.velocity, state.angular_velocity);
    contact.step_velocity = relative(state.half_step_velocity, state.half_step_angular_velocity);
    contact.stiffness = normalStiffness(ri, rj);
    contact.effective_mass =
        1.0 / (p.inverse_mass[static_cast<std::size_t>(i)] + p.inverse_mass[static_cast<std::size_t>(j)]);
    const Vec3 force = contactForce(contact, damping_ratio_, tangential_ratio_, friction_, state.time_step,
                                    pairs.tangential.col(col), stats);
    pairs.force.col(col) = force;
    const Vec3 lever = contact.normal.cross(force);
    out.force.col(i) += force;
    out.force.col(j) -= force;
    out.torque.col(i) += arm_i * lever;
    out.torque.col(j) += arm_j * lever;
    recordOverlap(stats, contact.overlap, 2.0 * std::min(ri, rj), pairs.first[c]);
  }
  out.statistics.merge(stats);
}

void LinearSpringDashpot::addWallForces(const ContactKinematics& state, WallContacts& contacts, std::size_t begin,
                                        std::size_t end, ContactAccumulator& out) const {
  const Particles& p = state.particles;
  ContactStatistics stats;
  for (std::size_t c = begin; c < end; ++c) {
    const auto i = static_cast<Eigen::Index>(contacts.particle[c]);
    const auto col = static_cast<Eigen::Index>(c);
    const Wall& wall = p.walls[static_cast<std::size_t>(contacts.wall[c])];
    const double ri = p.radius[static_cast<std::size_t>(i)];
    const double distance = (p.position.col(i) - wall.point).dot(wall.normal);
    if (distance > ri) {
      contacts.tangential.col(col).setZero();
      contacts.force.col(col).setZero();
      continue;
    }
    ContactPoint contact;
    contact.normal = -wall.normal;
    contact.overlap = ri - distance;
    const double arm = distance;  // the contact point is on the wall plane
    contact.velocity = state.velocity.col(i) + arm * state.angular_velocity.col(i).cross(contact.normal);
    contact.step_velocity =
        state.half_step_velocity.col(i) + arm * state.half_step_angular_velocity.col(i).cross(contact.normal);
    contact.stiffness = normalStiffness(ri, std::numeric_limits<double>::infinity());
    contact.effective_mass = 1.0 / p.inverse_mass[static_cast<std::size_t>(i)];
    const Vec3 force = contactForce(contact, damping_ratio_, tangential_ratio_, friction_, state.time_step,
                                    contacts.tangential.col(col), stats);
    contacts.force.col(col) = force;
    out.force.col(i) += force;
    out.torque.col(i) += arm * contact.normal.cross(force);
    recordOverlap(stats, contact.overlap, 2.0 * ri, contacts.particle[c]);
  }
  out.statistics.merge(stats);
}

void registerContactSpringDashpot(Registrar& registrar) { registerType<LinearSpringDashpot>(registrar); }

}  // namespace bedload::plugins
