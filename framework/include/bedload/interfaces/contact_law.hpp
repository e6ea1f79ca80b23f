// Contact law interface (kind `contact_law`).
//
// A contact law turns the neighbour pairs of a DEM step into forces and
// torques. Like a LAMMPS pair style it is called once per batch of pairs (one
// virtual call per thread per step), never per contact, and loops inside.
//
// Geometry seen by the law, for a pair (i, j) with j's periodic image shifted
// by (s_x L_x, s_y L_y, 0):
//     b = x_j + shift - x_i,  n = b / |b|,  overlap delta = r_i + r_j - |b|,
//     lever arms a_i = r_i - delta/2, a_j = r_j - delta/2,
//     relative velocity at the contact point  v_c = v_i - v_j + (a_i w_i + a_j w_j) x n.
// The law adds the force on i (and minus it on j), the torques a_i n x F and
// a_j n x F, records F per pair (for stress averages), and keeps per-contact
// history (historySize() doubles, e.g. the tangential spring) in the pair
// list, which the neighbour list carries across rebuilds. Laws derive from
// PairwiseContactLaw (pairwise_contact_law.hpp), which does all of this and
// leaves the law its force.
//
// Velocities: `velocity` is the estimate of v(t + dt) used by velocity-
// dependent forces (dashpots); `half_step_velocity` is (x(t + dt) - x(t)) / dt,
// the displacement of the step, used by incremental springs.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"
#include "bedload/data/particles.hpp"

namespace bedload {

// Neighbour pairs (Verlet list) with their per-contact history and the force
// of the last evaluation. Matrices may hold spare columns beyond size().
struct BEDLOAD_API ContactPairs {
  explicit ContactPairs(Eigen::Index history_size = 0) : history(history_size, 0) {}
  std::vector<std::int32_t> first, second;
  std::vector<std::int8_t> shift_x, shift_y;  // periodic image of `second`, in box lengths
  Eigen::MatrixXd history;                    // the law's history, one column per pair, 0 when open
  Eigen::Matrix3Xd force;                     // force on `first` (N), 0 when open
  // 1 when the pair may hold a force or history: touching at the last
  // evaluation, or new to the list (the law clears a pair once, as it separates).
  std::vector<std::uint8_t> loaded;

  std::size_t size() const { return first.size(); }
  // Exactly `count` pairs, each to be set by setNew (their fields are left as
  // they were: a list reused from rebuild to rebuild touches no new memory).
  void resizeUnset(std::size_t count);
  // Pair c as new to the list: its spheres and image, loaded, no history, no force.
  void setNew(std::size_t c, std::int32_t i, std::int32_t j, std::int8_t image_x, std::int8_t image_y) {
    first[c] = i, second[c] = j, shift_x[c] = image_x, shift_y[c] = image_y, loaded[c] = 1;
    history.col(static_cast<Eigen::Index>(c)).setZero();
    force.col(static_cast<Eigen::Index>(c)).setZero();
  }
};

// Sphere-wall candidates with their history.
struct BEDLOAD_API WallContacts {
  explicit WallContacts(Eigen::Index history_size = 0) : history(history_size, 0) {}
  std::vector<std::int32_t> particle, wall;
  Eigen::MatrixXd history;
  Eigen::Matrix3Xd force;  // force on the particle (N)

  std::size_t size() const { return particle.size(); }
  void push(std::int32_t i, std::int32_t w);
};

// The contact network of a DEM stage, for averagers (port type "contacts").
class BEDLOAD_API ContactNetwork : public PortData {
 public:
  static constexpr std::string_view type_name = "contacts";
  std::string_view typeName() const override { return type_name; }
  const ContactPairs* pairs = nullptr;  // set when the DEM initialises
  const WallContacts* walls = nullptr;
};

struct BEDLOAD_API ContactKinematics {
  const Particles& particles;
  const Eigen::Matrix3Xd& velocity;
  const Eigen::Matrix3Xd& angular_velocity;
  const Eigen::Matrix3Xd& half_step_velocity;
  const Eigen::Matrix3Xd& half_step_angular_velocity;
  double time_step;
};

// Summary of the contacts of one evaluation.
struct BEDLOAD_API ContactStatistics {
  std::size_t touching = 0;
  double max_overlap_ratio = 0.0;  // largest delta / min(d_i, d_j)
  std::int32_t max_overlap_particle = -1;
  double max_overlap = 0.0;  // largest delta (m)
  double elastic_energy = 0.0;  // energy stored in the springs (J)

  void merge(const ContactStatistics& other);
};

// Where one thread's contacts put their forces (sized to the particle count).
// Aligned to a cache line so that neighbouring threads' accumulators never
// share one; laws should still count statistics locally and merge once.
struct BEDLOAD_API ContactAccumulator {
  alignas(64) Eigen::Matrix3Xd force;
  Eigen::Matrix3Xd torque;
  ContactStatistics statistics;
};

class BEDLOAD_API ContactLaw : public Closure {
 public:
  static constexpr Kind kind = Kind::ContactLaw;

  // Before the run: checks that the scene allows the law (e.g. a stiffness rule
  // that weighs the planned grains) and fixes scene-dependent constants.
  // Throws std::invalid_argument with the reason when it cannot.
  virtual void prepare(const Particles& scene) = 0;
  // The step the forces will be evaluated at, before the first evaluation and
  // whenever it changes (the DEM engine calls it each step): a law whose
  // constants depend on it tabulates them again. Forces asked at another step
  // than the last one set are refused (std::logic_error).
  virtual void setTimeStep(double dt) = 0;
  // The scene-dependent constants prepare() fixed and the choices that shape the
  // forces beyond the parameters' values, as (name, value in SI units), for the run's
  // summary and the bed cache's key (e.g. the rigid-grain rule's {"max_pressure", P_max}).
  virtual std::vector<std::pair<std::string, double>> resolvedConstants() const { return {}; }
  // Doubles of history the law keeps per contact (the rows of ContactPairs::history).
  virtual int historySize() const = 0;
  // Duration of a binary collision between spheres of the given radii and
  // masses (infinite mass: a fixed sphere; infinite radius: a wall) meeting at
  // the normal speed `impact_velocity` (a law whose duration depends on it,
  // such as Hertz's t_c ~ v^-1/5, is shortest at the fastest impact).
  virtual double binaryContactTime(double radius_i, double mass_i, double radius_j, double mass_j,
                                   double impact_velocity) const = 0;
  // Adds the contact forces of pairs [begin, end) to `out`.
  virtual void addPairForces(const ContactKinematics& state, ContactPairs& pairs, std::size_t begin, std::size_t end,
                             ContactAccumulator& out) const = 0;
  // Adds the forces of sphere-wall candidates [begin, end) to `out`.
  virtual void addWallForces(const ContactKinematics& state, WallContacts& contacts, std::size_t begin,
                             std::size_t end, ContactAccumulator& out) const = 0;
};

inline constexpr double kInfiniteMass = std::numeric_limits<double>::infinity();

// 1/m_i + 1/m_j of a binaryContactTime query, an infinite mass counting 0.
inline double inverseMassSum(double mass_i, double mass_j) {
  return (mass_i == kInfiniteMass ? 0.0 : 1.0 / mass_i) + (mass_j == kInfiniteMass ? 0.0 : 1.0 / mass_j);
}

}  // namespace bedload
