// The contact-law kernel: the pair loop that every contact law shares.
//
// A law derives from PairwiseContactLaw<Law, Constants> (CRTP) and supplies only what is
// its own; the loops below are instantiated inside the law's plugin, so there
// is still no virtual call per contact, and the force function is inlined into
// them. The framework does, per candidate pair (i, j), j's periodic image
// shifted by (s_x L_x, s_y L_y, 0):
//     b = x_j + shift - x_i,  n = b / |b|,  delta = r_i + r_j - |b|  (touching when delta >= 0),
//     lever arms a_i = r_i - delta/2, a_j = r_j - delta/2,
//     v_c = v_i - v_j + (a_i w_i + a_j w_j) x n   (at v(t + dt) and at the step's displacement),
// then adds F to i and -F to j, the torques a_i n x F and a_j n x F, records F
// per pair, clears the history of pairs that are apart, and keeps the
// statistics (touching count, largest overlap and delta / min(d_i, d_j), the
// stored elastic energy). A sphere-wall contact has n = -wall normal and its
// lever arm at the wall plane.
//
// The law supplies:
//     static constexpr int history_size;          doubles of history per contact (0: none)
//     Constants (the template's second argument)  what its force needs of one pair of classes
//     void prepareScene(const Particles&);        scene-dependent constants; throws
//                                                 std::invalid_argument when the scene does not allow the law
//     Constants constantsOf(const ClassPair& pair) const;
//     Vec3 contactForce(const ContactPoint&, const Constants&, double dt,
//                       ContactHistory<history_size> history, double& elastic_energy) const;
//                                                 the force on i; updates the history in place
//                                                 and adds the energy its springs store
//     double binaryContactTime(...) const;        the time-step query of ContactLaw
// Constants are tabulated per pair of classes (and per class against a wall)
// at prepare(), so the force does no per-contact work that depends on the
// classes alone.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "bedload/interfaces/contact_law.hpp"

namespace bedload {

// What a law's force sees of one touching contact.
struct ContactPoint {
  Eigen::Vector3d normal;         // from i towards j (or the wall)
  double overlap;                 // delta >= 0
  Eigen::Vector3d velocity;       // relative velocity at the contact point, end-of-step estimate
  Eigen::Vector3d step_velocity;  // the same from the step's displacement
};

// A pair of classes (or a class and a wall) as a law's constants see it.
struct ClassPair {
  double radius_i, radius_j;  // radius_j infinite: a wall
  double inverse_mass;        // 1/m_i + 1/m_j, with 1/m = 0 for a fixed sphere or a wall
};

// A contact's history: `size` doubles kept in the pair list between steps.
template <int size>
using ContactHistory = Eigen::Map<Eigen::Matrix<double, size, 1>>;

// The incremental tangential spring that laws with Coulomb friction share:
// s is turned into the new contact plane at its length (the normal turns as the
// pair rolls), then grows by the step's tangential displacement v_t dt.
[[gnu::always_inline]] inline Eigen::Vector3d advancedSpring(const Eigen::Vector3d& spring, const ContactPoint& c,
                                                             double dt) {
  const Eigen::Vector3d& n = c.normal;
  Eigen::Vector3d s = spring;
  const double length_squared = s.squaredNorm();
  if (length_squared > 0.0) {
    s -= s.dot(n) * n;
    const double projected_squared = s.squaredNorm();
    if (projected_squared > 0.0) s *= std::sqrt(length_squared / projected_squared);
  }
  s += (c.step_velocity - c.step_velocity.dot(n) * n) * dt;
  return s;
}

// Coulomb sliding: shortens s so that |k_t s| <= mu f_n (the spring stays at the limit).
[[gnu::always_inline]] inline void capAtCoulomb(Eigen::Vector3d& spring, double shear_stiffness, double limit) {
  const double shear_squared = shear_stiffness * shear_stiffness * spring.squaredNorm();
  if (shear_squared > limit * limit) spring *= limit / std::sqrt(shear_squared);
}

template <class Law, class Constants>
class PairwiseContactLaw : public ContactLaw {
 public:
  int historySize() const final { return Law::history_size; }

  void prepare(const Particles& scene) final {
    law().prepareScene(scene);
    class_count_ = scene.classes.size();
    pair_constants_.clear();
    wall_constants_.clear();
    pair_inverse_min_diameter_.clear();
    wall_inverse_diameter_.clear();
    for (const auto& a : scene.classes) {
      for (const auto& b : scene.classes) {
        pair_constants_.push_back(law().constantsOf({0.5 * a.diameter, 0.5 * b.diameter, a.inverseMass() + b.inverseMass()}));
        pair_inverse_min_diameter_.push_back(1.0 / std::min(a.diameter, b.diameter));
      }
      wall_constants_.push_back(
          law().constantsOf({0.5 * a.diameter, std::numeric_limits<double>::infinity(), a.inverseMass()}));
      wall_inverse_diameter_.push_back(1.0 / a.diameter);
    }
  }

  void addPairForces(const ContactKinematics& state, ContactPairs& pairs, std::size_t begin, std::size_t end,
                     ContactAccumulator& out) const final {
    using Vec3 = Eigen::Vector3d;
    const Particles& p = state.particles;
    const auto& x = p.position;
    const double lx = p.box.length_x, ly = p.box.length_y;
    requirePrepared(p, pairs.history.rows());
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
        historyOf(pairs.history, col).setZero();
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
      const std::size_t class_pair =
          static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(i)]) * class_count_ +
          static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(j)]);
      const Vec3 force = evaluate(contact, pair_constants_[class_pair], state.time_step, pairs.history, col, stats);
      pairs.force.col(col) = force;
      const Vec3 lever = contact.normal.cross(force);
      out.force.col(i) += force;
      out.force.col(j) -= force;
      out.torque.col(i) += arm_i * lever;
      out.torque.col(j) += arm_j * lever;
      recordOverlap(stats, contact.overlap, pair_inverse_min_diameter_[class_pair], pairs.first[c]);
    }
    out.statistics.merge(stats);
  }

  void addWallForces(const ContactKinematics& state, WallContacts& contacts, std::size_t begin, std::size_t end,
                     ContactAccumulator& out) const final {
    const Particles& p = state.particles;
    requirePrepared(p, contacts.history.rows());
    ContactStatistics stats;
    for (std::size_t c = begin; c < end; ++c) {
      const auto i = static_cast<Eigen::Index>(contacts.particle[c]);
      const auto col = static_cast<Eigen::Index>(c);
      const Wall& wall = p.walls[static_cast<std::size_t>(contacts.wall[c])];
      const double ri = p.radius[static_cast<std::size_t>(i)];
      const double distance = (p.position.col(i) - wall.point).dot(wall.normal);
      if (distance > ri) {
        historyOf(contacts.history, col).setZero();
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
      const auto class_of = static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(i)]);
      const Eigen::Vector3d force =
          evaluate(contact, wall_constants_[class_of], state.time_step, contacts.history, col, stats);
      contacts.force.col(col) = force;
      out.force.col(i) += force;
      out.torque.col(i) += arm * contact.normal.cross(force);
      recordOverlap(stats, contact.overlap, wall_inverse_diameter_[class_of], contacts.particle[c]);
    }
    out.statistics.merge(stats);
  }

 private:
  const Law& law() const { return static_cast<const Law&>(*this); }
  Law& law() { return static_cast<Law&>(*this); }

  [[gnu::always_inline]] inline Eigen::Vector3d evaluate(const ContactPoint& contact,
                                                         const Constants& constants, double dt,
                                                         Eigen::MatrixXd& history, Eigen::Index col,
                                                         ContactStatistics& stats) const {
    double energy = 0.0;
    const Eigen::Vector3d force = law().contactForce(contact, constants, dt, historyOf(history, col), energy);
    stats.touching += 1;
    stats.elastic_energy += energy;
    return force;
  }

  // Column `col` of the history as a fixed-size vector (the matrix has history_size rows).
  static auto historyOf(Eigen::MatrixXd& history, Eigen::Index col) {
    return ContactHistory<Law::history_size>(history.data() + Law::history_size * col);
  }

  static void recordOverlap(ContactStatistics& stats, double overlap, double inverse_diameter, std::int32_t particle) {
    stats.max_overlap = std::max(stats.max_overlap, overlap);
    const double ratio = overlap * inverse_diameter;
    if (ratio > stats.max_overlap_ratio) {
      stats.max_overlap_ratio = ratio;
      stats.max_overlap_particle = particle;
    }
  }

  void requirePrepared(const Particles& scene, Eigen::Index history_rows) const {
    if (scene.classes.size() != class_count_)
      throw std::logic_error("contact law '" + name() + "': prepare() was not called for this scene (" +
                             std::to_string(scene.classes.size()) + " classes, prepared for " +
                             std::to_string(class_count_) + ")");
    if (history_rows != Law::history_size)
      throw std::logic_error("contact law '" + name() + "' keeps " + std::to_string(Law::history_size) +
                             " history values per contact, and the pair list holds " + std::to_string(history_rows));
  }

  std::size_t class_count_ = 0;
  std::vector<Constants> pair_constants_;  // [class_i * class_count_ + class_j]
  std::vector<Constants> wall_constants_;  // [class]
  std::vector<double> pair_inverse_min_diameter_;        // 1 / min(d_i, d_j), same index
  std::vector<double> wall_inverse_diameter_;            // 1 / d_i, [class]
};

}  // namespace bedload
