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
// Vectorised: pairs go through in batches of 128. (1) The branch vectors and
// the list of the touching pairs, compressed into lanes (touching_pairs.hpp:
// with AVX-512 8 pairs per instruction, elsewhere a scalar loop with the same
// bits); (2) their forces, one
// contact per SIMD lane, the lanes padded to a multiple of 8: the particle data
// are gathered, the force function runs on all lanes at once, and every result
// goes to contiguous lane arrays (the compiler has no scatter store on this
// target); (3) the results written back to the pair list and added to the
// particles, in pair order (scalar: two lanes may share a particle). With GCC 12
// and -march=native on this AVX-512 host (an AMD EPYC, tuned as znver3), (2)
// compiles to 512-bit vector code, 8 contacts per instruction with hardware
// gathers (check: -fopt-info-vec reports the loop "vectorized using 64 byte
// vectors"). It needs -fno-math-errno (sqrt), branch-free force functions
// (selects) and plain Vec3 arithmetic: Eigen's 3-vectors emit SSE intrinsics
// that stop the loop from vectorising. A force function the compiler cannot
// vectorise still runs, one lane at a time. Per contact the arithmetic is that
// of a scalar loop and the sums are in pair order.
// Measured (monodisperse reference, flowing, TSC cycles at 2.6 GHz per listed
// pair, 28 % of them touching): (1) 17, (2) 55-79 per touching contact, (3) 25-31
// per touching contact; the contact phase 10-12 % shorter than the scalar loop's
// (alternated runs). The AVX-512 listing of (1) shortened the bidisperse bed's
// contact phase by another 4-7 % (7.76-7.79 s against 8.13-8.39 s, 0.2 s branch).
//
// The law supplies:
//     static constexpr int history_size;          doubles of history per contact (0: none)
//     Constants (the template's second argument)  what its force needs of one pair of classes
//     void prepareScene(const Particles&);        scene-dependent constants; throws
//                                                 std::invalid_argument when the scene does not allow the law
//     Constants constantsOf(const ClassPair& pair) const;   pair.time_step: the step (0 before one is set);
//                                                 a damping calibrated for the discrete step reads it
//     Vec3 contactForce(const ContactPoint&, const Constants&, double dt,
//                       ContactHistory<history_size>& history, double& elastic_energy) const;
//                                                 the force on i; updates the history in place
//                                                 and sets the energy its springs store;
//                                                 written without branches (selects), so that it vectorises
//     double binaryContactTime(...) const;        the time-step query of ContactLaw
// Constants are tabulated per pair of classes (and per class against a wall)
// at prepare(), so the force does no per-contact work that depends on the
// classes alone.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "bedload/core/vec3.hpp"
#include "bedload/interfaces/contact_law.hpp"
#include "bedload/interfaces/touching_pairs.hpp"

namespace bedload {

// What a law's force sees of one touching contact.
struct ContactPoint {
  Vec3 normal;         // from i towards j (or the wall)
  double overlap;      // delta >= 0
  Vec3 velocity;       // relative velocity at the contact point, end-of-step estimate
  Vec3 step_velocity;  // the same from the step's displacement
};

// A pair of classes (or a class and a wall) as a law's constants see it.
struct ClassPair {
  double radius_i, radius_j;  // radius_j infinite: a wall
  double inverse_mass;        // 1/m_i + 1/m_j, with 1/m = 0 for a fixed sphere or a wall
  double time_step = 0.0;     // the step the forces are evaluated at (0: not known, continuous time)
};

// A contact's history: `size` doubles kept in the pair list between steps.
template <int size>
struct ContactHistory {
  double values[size > 0 ? size : 1] = {};

  // Values [offset, offset + 3) as a vector, and back.
  [[gnu::always_inline]] Vec3 vector(int offset = 0) const {
    return {values[offset], values[offset + 1], values[offset + 2]};
  }
  [[gnu::always_inline]] void setVector(const Vec3& v, int offset = 0) {
    values[offset] = v.x;
    values[offset + 1] = v.y;
    values[offset + 2] = v.z;
  }
};

// The incremental tangential spring that laws with Coulomb friction share:
// s is turned into the new contact plane at its length (the normal turns as the
// pair rolls), then grows by the step's tangential displacement v_t dt.
// Branch-free (both sides of each choice are computed, then one is selected;
// a discarded quotient may be inf or NaN), so that the kernel's contact loop
// vectorises; s = 0 stays 0.
[[gnu::always_inline]] inline Vec3 advancedSpring(const Vec3& spring, const ContactPoint& c, double dt) {
  const Vec3& n = c.normal;
  const Vec3 projected = spring - dot(spring, n) * n;
  const double projected_squared = squaredNorm(projected);
  const double rescale = std::sqrt(squaredNorm(spring) / projected_squared);
  const Vec3 turned = projected * (projected_squared > 0.0 ? rescale : 1.0);
  return turned + (c.step_velocity - dot(c.step_velocity, n) * n) * dt;
}

// Coulomb sliding: shortens s so that |k_t s| <= mu f_n (the spring stays at the limit). Branch-free.
[[gnu::always_inline]] inline Vec3 cappedAtCoulomb(const Vec3& spring, double shear_stiffness, double limit) {
  const double shear_squared = shear_stiffness * shear_stiffness * squaredNorm(spring);
  const double shortening = limit / std::sqrt(shear_squared);
  return spring * (shear_squared > limit * limit ? shortening : 1.0);
}

template <class Law, class Constants>
class PairwiseContactLaw : public ContactLaw {
 public:
  int historySize() const final { return Law::history_size; }

  void prepare(const Particles& scene) final {
    law().prepareScene(scene);
    class_count_ = scene.classes.size();
    pair_shapes_.clear();
    wall_shapes_.clear();
    pair_inverse_min_diameter_.clear();
    wall_inverse_diameter_.clear();
    for (const auto& a : scene.classes) {
      for (const auto& b : scene.classes) {
        pair_shapes_.push_back({0.5 * a.diameter, 0.5 * b.diameter, a.inverseMass() + b.inverseMass()});
        pair_inverse_min_diameter_.push_back(1.0 / std::min(a.diameter, b.diameter));
      }
      wall_shapes_.push_back({0.5 * a.diameter, std::numeric_limits<double>::infinity(), a.inverseMass()});
      wall_inverse_diameter_.push_back(1.0 / a.diameter);
    }
    tabulate();
  }

  void setTimeStep(double dt) final {
    if (dt == time_step_) return;
    time_step_ = dt;
    tabulate();
  }

  // Pairs are evaluated in batches of kBatch (see PairBatch): the touching test
  // over the batch, the touching pairs' forces one contact per SIMD lane, then
  // the forces added to the particles in pair order.
  void addPairForces(const ContactKinematics& state, ContactPairs& pairs, std::size_t begin, std::size_t end,
                     ContactAccumulator& out) const final {
    requirePrepared(state, pairs.history.rows());
    ContactStatistics stats;  // local: no cache line shared with other threads in the loop
    PairBatch batch;
    for (std::size_t first = begin; first < end; first += kBatch) {
      const std::size_t count = std::min(kBatch, end - first);
      const std::size_t touching = listTouchingPairs(state.particles, pairs, first, count, batch);
      touchingForces(state, pairs, first, touching, batch);
      addToParticles(pairs, first, touching, batch, out, stats);
    }
    out.statistics.merge(stats);
  }

  // Sphere-wall candidates: few (one per sphere near a wall), so one at a time.
  void addWallForces(const ContactKinematics& state, WallContacts& contacts, std::size_t begin, std::size_t end,
                     ContactAccumulator& out) const final {
    const Particles& p = state.particles;
    requirePrepared(state, contacts.history.rows());
    ContactStatistics stats;
    for (std::size_t c = begin; c < end; ++c) {
      const std::ptrdiff_t i = contacts.particle[c];
      const auto col = static_cast<Eigen::Index>(c);
      const Wall& wall = p.walls[static_cast<std::size_t>(contacts.wall[c])];
      const double ri = p.radius[static_cast<std::size_t>(i)];
      const double distance = (p.position.col(i) - wall.point).dot(wall.normal);
      if (distance > ri) {
        contacts.history.col(col).setZero();
        contacts.force.col(col).setZero();
        continue;
      }
      ContactPoint contact;
      contact.normal = Vec3{-wall.normal.x(), -wall.normal.y(), -wall.normal.z()};
      contact.overlap = ri - distance;
      const double arm = distance;  // the contact point is on the wall plane
      contact.velocity = Vec3::at(state.velocity.data(), i) + arm * cross(Vec3::at(state.angular_velocity.data(), i), contact.normal);
      contact.step_velocity = Vec3::at(state.half_step_velocity.data(), i) +
                              arm * cross(Vec3::at(state.half_step_angular_velocity.data(), i), contact.normal);
      const auto class_of = static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(i)]);
      ContactHistory<Law::history_size> history;
      for (int r = 0; r < Law::history_size; ++r) history.values[r] = contacts.history(r, col);
      double energy = 0.0;
      const Vec3 f = law().contactForce(contact, wall_constants_[class_of], state.time_step, history, energy);
      for (int r = 0; r < Law::history_size; ++r) contacts.history(r, col) = history.values[r];
      const Eigen::Vector3d force(f.x, f.y, f.z);
      const Vec3 lever = cross(contact.normal, f);
      contacts.force.col(col) = force;
      out.force.col(i) += force;
      out.torque.col(i) += arm * Eigen::Vector3d(lever.x, lever.y, lever.z);
      recordOverlap(stats, contact.overlap, contact.overlap * wall_inverse_diameter_[class_of], contacts.particle[c]);
      stats.elastic_energy += energy;
      stats.touching += 1;
    }
    out.statistics.merge(stats);
  }

 private:
  static constexpr std::size_t kBatch = TouchingPairs::kBatch;
  static constexpr std::size_t kLanes = 8;  // doubles in a 512-bit vector: lanes are padded to a multiple
  static constexpr int kHistoryRows = Law::history_size > 0 ? Law::history_size : 1;

  // A batch's scratch, on the stack, per touching contact (lane): what the
  // listing gives (TouchingPairs), then the force on i, the torques on i and
  // j, the new history, delta, delta / min(d_i, d_j) and the stored energy.
  struct PairBatch : TouchingPairs {
    alignas(64) double fx[kBatch], fy[kBatch], fz[kBatch];
    alignas(64) double tix[kBatch], tiy[kBatch], tiz[kBatch], tjx[kBatch], tjy[kBatch], tjz[kBatch];
    alignas(64) double history[kHistoryRows][kBatch];
    alignas(64) double overlap[kBatch], overlap_ratio[kBatch], energy[kBatch];
  };

  // The forces of the batch's touching contacts, one per SIMD lane: reads the
  // particles and the pair list, writes only the batch's lane arrays.
  void touchingForces(const ContactKinematics& state, const ContactPairs& pairs, std::size_t first,
                      std::size_t touching, PairBatch& batch) const {
    if (touching == 0) return;
    // Lanes up to a multiple of kLanes repeat the last contact (results unused), so no scalar remainder runs.
    const std::size_t lanes = (touching + kLanes - 1) & ~(kLanes - 1);
    for (std::size_t lane = touching; lane < lanes; ++lane) repeatLane(batch, touching - 1, lane);
    const Particles& p = state.particles;
    const double* radius = p.radius.data();
    const std::int32_t* class_index = p.class_index.data();
    const double* v = state.velocity.data();
    const double* w = state.angular_velocity.data();
    const double* step_v = state.half_step_velocity.data();
    const double* step_w = state.half_step_angular_velocity.data();
    const double* old_history = pairs.history.data() + Law::history_size * static_cast<std::ptrdiff_t>(first);
    const Constants* constants = pair_constants_.data();
    const double* inverse_min_diameter = pair_inverse_min_diameter_.data();
    const auto class_count = static_cast<std::ptrdiff_t>(class_count_);
    const double dt = state.time_step;
#pragma GCC ivdep  // lanes read the batch's pair arrays and write its lane arrays: no dependence between lanes
    for (std::size_t lane = 0; lane < lanes; ++lane) {
      const std::ptrdiff_t k = batch.offset[lane];
      const std::ptrdiff_t i = batch.i[lane], j = batch.j[lane];
      const double distance = std::sqrt(batch.distance_squared[lane]);
      ContactPoint contact;
      contact.normal = Vec3{batch.bx[lane], batch.by[lane], batch.bz[lane]} / distance;
      contact.overlap = batch.reach[lane] - distance;
      const double arm_i = radius[i] - 0.5 * contact.overlap, arm_j = radius[j] - 0.5 * contact.overlap;
      contact.velocity = relativeVelocity(v, w, i, j, arm_i, arm_j, contact.normal);
      contact.step_velocity = relativeVelocity(step_v, step_w, i, j, arm_i, arm_j, contact.normal);
      ContactHistory<Law::history_size> history;
      for (int r = 0; r < Law::history_size; ++r) history.values[r] = old_history[Law::history_size * k + r];
      const std::ptrdiff_t class_pair = class_index[i] * class_count + class_index[j];
      const Vec3 f = law().contactForce(contact, constants[class_pair], dt, history, batch.energy[lane]);
      for (int r = 0; r < Law::history_size; ++r) batch.history[r][lane] = history.values[r];
      const Vec3 lever = cross(contact.normal, f);
      batch.fx[lane] = f.x;
      batch.fy[lane] = f.y;
      batch.fz[lane] = f.z;
      batch.tix[lane] = arm_i * lever.x;
      batch.tiy[lane] = arm_i * lever.y;
      batch.tiz[lane] = arm_i * lever.z;
      batch.tjx[lane] = arm_j * lever.x;
      batch.tjy[lane] = arm_j * lever.y;
      batch.tjz[lane] = arm_j * lever.z;
      batch.overlap[lane] = contact.overlap;
      batch.overlap_ratio[lane] = contact.overlap * inverse_min_diameter[class_pair];
    }
  }

  // Lane `to` a copy of lane `from`'s contact (padding).
  static void repeatLane(PairBatch& batch, std::size_t from, std::size_t to) {
    batch.offset[to] = batch.offset[from];
    batch.i[to] = batch.i[from];
    batch.j[to] = batch.j[from];
    batch.bx[to] = batch.bx[from];
    batch.by[to] = batch.by[from];
    batch.bz[to] = batch.bz[from];
    batch.distance_squared[to] = batch.distance_squared[from];
    batch.reach[to] = batch.reach[from];
  }

  // v_i - v_j + (a_i w_i + a_j w_j) x n, from arrays of 3-vectors.
  [[gnu::always_inline]] static Vec3 relativeVelocity(const double* v, const double* w, std::ptrdiff_t i,
                                                      std::ptrdiff_t j, double arm_i, double arm_j, const Vec3& n) {
    return Vec3::at(v, i) - Vec3::at(v, j) + cross(arm_i * Vec3::at(w, i) + arm_j * Vec3::at(w, j), n);
  }

  // The batch's results into the pair list and onto the particles, in pair
  // order (two lanes may share a particle, so this pass is scalar), and the statistics.
  static void addToParticles(ContactPairs& pairs, std::size_t first, std::size_t touching, const PairBatch& batch,
                             ContactAccumulator& out, ContactStatistics& stats) {
    double* force = out.force.data();
    double* torque = out.torque.data();
    for (std::size_t lane = 0; lane < touching; ++lane) {
      const std::size_t c = first + static_cast<std::size_t>(batch.offset[lane]);
      const auto col = static_cast<Eigen::Index>(c);
      for (int r = 0; r < Law::history_size; ++r) pairs.history(r, col) = batch.history[r][lane];
      pairs.force.col(col) = Eigen::Vector3d(batch.fx[lane], batch.fy[lane], batch.fz[lane]);
      const std::ptrdiff_t i = pairs.first[c], j = pairs.second[c];
      force[3 * i] += batch.fx[lane];
      force[3 * i + 1] += batch.fy[lane];
      force[3 * i + 2] += batch.fz[lane];
      force[3 * j] -= batch.fx[lane];
      force[3 * j + 1] -= batch.fy[lane];
      force[3 * j + 2] -= batch.fz[lane];
      torque[3 * i] += batch.tix[lane];
      torque[3 * i + 1] += batch.tiy[lane];
      torque[3 * i + 2] += batch.tiz[lane];
      torque[3 * j] += batch.tjx[lane];
      torque[3 * j + 1] += batch.tjy[lane];
      torque[3 * j + 2] += batch.tjz[lane];
      recordOverlap(stats, batch.overlap[lane], batch.overlap_ratio[lane], pairs.first[c]);
      stats.elastic_energy += batch.energy[lane];
    }
    stats.touching += touching;
  }

  const Law& law() const { return static_cast<const Law&>(*this); }
  Law& law() { return static_cast<Law&>(*this); }

  static void recordOverlap(ContactStatistics& stats, double overlap, double overlap_ratio, std::int32_t particle) {
    stats.max_overlap = std::max(stats.max_overlap, overlap);
    if (overlap_ratio > stats.max_overlap_ratio) {
      stats.max_overlap_ratio = overlap_ratio;
      stats.max_overlap_particle = particle;
    }
  }

  // The law's constants of every pair of classes at the current step.
  void tabulate() {
    const auto at_step = [&](ClassPair pair) {
      pair.time_step = time_step_;
      return law().constantsOf(pair);
    };
    pair_constants_.clear();
    wall_constants_.clear();
    for (const ClassPair& pair : pair_shapes_) pair_constants_.push_back(at_step(pair));
    for (const ClassPair& pair : wall_shapes_) wall_constants_.push_back(at_step(pair));
  }

  void requirePrepared(const ContactKinematics& state, Eigen::Index history_rows) const {
    const Particles& scene = state.particles;
    if (state.time_step != time_step_)
      throw std::logic_error("contact law '" + name() + "': its constants are those of the step " +
                             std::to_string(time_step_) + " s, and the forces are asked at " +
                             std::to_string(state.time_step) + " s (call setTimeStep first)");
    if (scene.classes.size() != class_count_)
      throw std::logic_error("contact law '" + name() + "': prepare() was not called for this scene (" +
                             std::to_string(scene.classes.size()) + " classes, prepared for " +
                             std::to_string(class_count_) + ")");
    if (history_rows != Law::history_size)
      throw std::logic_error("contact law '" + name() + "' keeps " + std::to_string(Law::history_size) +
                             " history values per contact, and the pair list holds " + std::to_string(history_rows));
  }

  std::size_t class_count_ = 0;
  double time_step_ = 0.0;
  std::vector<ClassPair> pair_shapes_, wall_shapes_;  // the classes' radii and masses, indexed as below
  std::vector<Constants> pair_constants_;  // [class_i * class_count_ + class_j]
  std::vector<Constants> wall_constants_;  // [class]
  std::vector<double> pair_inverse_min_diameter_;        // 1 / min(d_i, d_j), same index
  std::vector<double> wall_inverse_diameter_;            // 1 / d_i, [class]
};

}  // namespace bedload
