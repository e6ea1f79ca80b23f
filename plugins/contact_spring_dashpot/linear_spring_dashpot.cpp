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
};

// Force on i, updating the tangential spring s in place. Inlined into both
// kernels: returned through the stack, the force cost a store-forwarding stall
// per contact (contact phase 7 % shorter inlined, alternated tools/bench runs).
[[gnu::always_inline]] inline Vec3 contactForce(const ContactPoint& c, const LinearSpringDashpot::PairConstants& k,
                                                double friction, double dt, Eigen::Ref<Vec3> spring,
                                                ContactStatistics& stats) {
  const Vec3& n = c.normal;
  const double normal_force = std::max(0.0, k.stiffness * c.overlap + k.damping * c.velocity.dot(n));

  Vec3 s = spring;
  const double length_squared = s.squaredNorm();
  if (length_squared > 0.0) {  // keep the spring in the contact plane as the normal turns, at its length
    s -= s.dot(n) * n;
    const double projected_squared = s.squaredNorm();
    if (projected_squared > 0.0) s *= std::sqrt(length_squared / projected_squared);
  }
  s += (c.step_velocity - c.step_velocity.dot(n) * n) * dt;

  const double limit = friction * normal_force;
  const double shear_squared = k.shear_stiffness * k.shear_stiffness * s.squaredNorm();
  if (shear_squared > limit * limit)  // sliding: the spring stays at the Coulomb limit
    s *= limit / std::sqrt(shear_squared);
  spring = s;

  stats.touching += 1;
  stats.elastic_energy += 0.5 * (k.stiffness * c.overlap * c.overlap + k.shear_stiffness * s.squaredNorm());
  return -normal_force * n - k.shear_stiffness * s;
}

void recordOverlap(ContactStatistics& stats, double overlap, double inverse_diameter, std::int32_t particle) {
  stats.max_overlap = std::max(stats.max_overlap, overlap);
  const double ratio = overlap * inverse_diameter;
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
  if (rigid_grain_rule_) {
    const double pressure = given_max_pressure_ > 0.0 ? given_max_pressure_ : scene.max_pressure;
    if (!(pressure > 0.0))
      throw std::invalid_argument("contact law '" + name() +
                                  "': the rigid-grain stiffness rule needs P_max, and this scene states none; set "
                                  "`max_pressure` or use `stiffness_rule: constant` with `normal_stiffness`");
    stiffness_scale_ = stiffness_ratio_ * pressure;
  }
  class_count_ = scene.classes.size();
  pair_constants_.clear();
  wall_constants_.clear();
  for (const auto& a : scene.classes) {
    for (const auto& b : scene.classes) pair_constants_.push_back(constantsOf(a, &b));
    wall_constants_.push_back(constantsOf(a, nullptr));
  }
}

// m_eff = 1 / (1/m_a + 1/m_b) with 1/m = 0 for a fixed sphere or a wall, as in the particles' inverse masses.
LinearSpringDashpot::PairConstants LinearSpringDashpot::constantsOf(const ParticleClass& a, const ParticleClass* b) const {
  const double radius_a = 0.5 * a.diameter;
  const double radius_b = b ? 0.5 * b->diameter : std::numeric_limits<double>::infinity();
  const double inverse_sum = a.inverseMass() + (b ? b->inverseMass() : 0.0);
  PairConstants k;
  k.stiffness = normalStiffness(radius_a, radius_b);
  k.damping = inverse_sum > 0.0 ? 2.0 * damping_ratio_ * std::sqrt(k.stiffness / inverse_sum) : 0.0;
  k.shear_stiffness = tangential_ratio_ * k.stiffness;
  k.inverse_min_diameter = 1.0 / (b ? std::min(a.diameter, b->diameter) : a.diameter);
  return k;
}

void LinearSpringDashpot::requirePrepared(const Particles& scene) const {
  if (scene.classes.size() != class_count_)
    throw std::logic_error("contact law '" + name() + "': prepare() was not called for this scene (" +
                           std::to_string(scene.classes.size()) + " classes, prepared for " +
                           std::to_string(class_count_) + ")");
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
  requirePrepared(p);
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
    const PairConstants& constants =
        pair_constants_[static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(i)]) * class_count_ +
                        static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(j)])];
    const Vec3 force = contactForce(contact, constants, friction_, state.time_step, pairs.tangential.col(col), stats);
    pairs.force.col(col) = force;
    const Vec3 lever = contact.normal.cross(force);
    out.force.col(i) += force;
    out.force.col(j) -= force;
    out.torque.col(i) += arm_i * lever;
    out.torque.col(j) += arm_j * lever;
    recordOverlap(stats, contact.overlap, constants.inverse_min_diameter, pairs.first[c]);
  }
  out.statistics.merge(stats);
}

void LinearSpringDashpot::addWallForces(const ContactKinematics& state, WallContacts& contacts, std::size_t begin,
                                        std::size_t end, ContactAccumulator& out) const {
  const Particles& p = state.particles;
  requirePrepared(p);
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
    const PairConstants& constants = wall_constants_[static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(i)])];
    const Vec3 force =
        contactForce(contact, constants, friction_, state.time_step, contacts.tangential.col(col), stats);
    contacts.force.col(col) = force;
    out.force.col(i) += force;
    out.torque.col(i) += arm * contact.normal.cross(force);
    recordOverlap(stats, contact.overlap, constants.inverse_min_diameter, contacts.particle[c]);
  }
  out.statistics.merge(stats);
}

void registerContactSpringDashpot(Registrar& registrar) { registerType<LinearSpringDashpot>(registrar); }

}  // namespace bedload::plugins
