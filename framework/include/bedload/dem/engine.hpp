// The DEM engine: velocity-Verlet integration of spheres in a periodic box.
//
// One step of length dt, with a = F / m and alpha = T / I from the previous
// force evaluation:
//     v_half = v + dt/2 a,            w_half = w + dt/2 alpha
//     x     += dt v_half              (spheres: no orientation is tracked)
//     F, T   = m g + F_ext + contacts(x, v_pred, w_pred; v_half, w_half),
//              v_pred = v_half + dt/2 a  (= v + dt a, an O(dt^2) estimate of v(t + dt))
//     v = v_half + dt/2 F / m,        w = w_half + dt/2 T / I
// Second order for position-dependent and velocity-dependent (dashpot) forces
// alike; symplectic when the forces depend on positions only. Gravity is
// g = |g| (sin a, 0, -cos a) on a slope of angle a. F_ext and T_ext are an
// accumulating port: other stages (fluid forces) add to them before each step,
// and the engine clears them once the step has used them.
//
// Contacts are evaluated in parallel: each thread takes a contiguous block of
// the pair list and adds into its own force buffer; the buffers are summed in
// block order, so a run is bit-identical for a given thread count. Block 0's
// buffer starts from m g + F_ext and becomes the particles' force (a swap), so
// one thread neither zeroes nor sums a buffer. The blocks
// are cut at each rebuild of the list so that each holds an equal share of the
// work, a listed pair counting 1 and a touching one (non-zero history, as
// carried by the rebuild) kTouchingPairWork more: the kernel's cost per
// touching contact over its cost per listed pair (pairwise_contact_law.hpp).
// Cut by pair count, the thread with the bed's bottom had a third more to do
// on the bidisperse bed.
//
// Every `reorder_interval` rebuilds of the neighbour list the particles are
// put in the order of the cells along a space-filling curve
// (NeighbourList::spatialOrder): the grains of a flowing bed drift away from
// the neighbours they were stored beside, and the pair loops' reads of the two
// spheres of a pair then miss the cache (on the bidisperse bed after 160 s of
// flow, the median |i - j| of a listed pair had grown from 620 to 2,389 and
// the contact phase had slowed by 10 %). Ids stay with their particles.
//
// The run stops (SimulationError), naming the step, the particle, its
// position and the quantity, on: a non-finite state (checked also before the
// step, so that a value broken by another stage is blamed on its particle,
// not on its neighbours), an overlap above `max_overlap_ratio` of the smaller
// diameter, a particle moving more than `max_step_displacement_ratio` of its
// diameter in one step, or a mobile particle below `Particles::floor` or above
// `Particles::ceiling` (escaped from the bed or the flow).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "bedload/core/export.hpp"
#include "bedload/core/thread_blocks.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/dem/neighbour_list.hpp"
#include "bedload/interfaces/contact_law.hpp"

namespace bedload {

struct BEDLOAD_API DemSettings {
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  double skin = 0.0;                // Verlet skin of a pair of resting spheres (m)
  double skin_lookahead = 0.0;      // s: a sphere's margin grows by its speed times this (NeighbourList)
  double max_overlap_ratio = 0.25;  // stop above this overlap / diameter
  double max_step_displacement_ratio = 0.1;  // stop when a particle moves more than this of its diameter in one step
  std::int64_t reorder_interval = 0;  // rebuilds of the neighbour list between reorders of the particles in space (0: never)
};

// g = magnitude (sin a, 0, -cos a), a = atan(slope).
BEDLOAD_API Eigen::Vector3d slopeGravity(double magnitude, double slope);

// Smallest binary contact time over all pairs of classes present (mobile-mobile,
// mobile-fixed and, when there are walls, mobile-wall), at the normal impact
// speed `impact_velocity` (m/s; the fastest the scene is expected to see).
BEDLOAD_API double smallestContactTime(const Particles& scene, const ContactLaw& law, double impact_velocity);

// Wall time spent in each part of the steps so far (s): the neighbour list
// (the displacement check and the rebuilds), the contact forces (pair and
// wall laws) and the rest (integration, the sum of the thread buffers, checks).
struct BEDLOAD_API DemPhaseTimes {
  double neighbour_search = 0.0, contact_forces = 0.0, integration = 0.0;
};

class BEDLOAD_API DemEngine {
 public:
  DemEngine(Particles& particles, std::shared_ptr<ContactLaw> law, DemSettings settings);

  // Builds the neighbour list and evaluates the forces of the initial state.
  void initialize();
  // Advances by dt; `step_index` only labels failure messages.
  void step(double dt, std::int64_t step_index);

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  const NeighbourList& neighbours() const { return neighbours_; }
  const ContactStatistics& contacts() const { return statistics_; }
  const DemSettings& settings() const { return settings_; }
  const DemPhaseTimes& phaseTimes() const { return phase_times_; }
  // Bytes held for the particles, the neighbour and contact lists and the step's work arrays.
  std::size_t memoryBytes() const;
  // Energy of the mobile grains in gravity, relative to z = 0 (J).
  double gravitationalEnergy() const;
  // Checkpoint of what the particles do not hold: the neighbour list, the
  // last contact statistics and the threads' blocks of the pair list (after
  // `initialize`, restoring replaces them).
  void save(const StateWriter& out) const;
  void restore(const StateReader& in);

 private:
  bool advance(double dt);
  void evaluateContacts(double dt);
  void reorderInSpace();
  void cutPairBlocks();
  void describeBlocks();
  void reserveBaseForces();
  void startForces(Eigen::Index first, Eigen::Index count);
  void takeBaseForces();
  void addOtherBlocks(Eigen::Index first, Eigen::Index count);
  void evaluateForces();
  bool finishStep(double dt);
  // Position, velocity and spin; with `with_external` also the external force and torque.
  void checkFinite(std::int64_t step_index, const char* when, bool with_external) const;
  bool anyBeyondLimits(Eigen::Index first, Eigen::Index count, double dt) const;
  // The displacement of the step beyond `max_step_displacement_ratio` of the
  // diameter (mobile particles): dt |v_half| / (2 r) > limit, squared. Branch-free
  // and defined here so that anyBeyondLimits' loop inlines it and vectorises.
  bool movedTooFar(Eigen::Index i, double dt) const {
    const auto k = static_cast<std::size_t>(i);
    const double largest_speed = settings_.max_step_displacement_ratio / dt * 2.0 * particles_.radius[k];
    return (particles_.fixed[k] == 0) & (half_velocity_.col(i).squaredNorm() > largest_speed * largest_speed);
  }
  // A mobile particle below the floor or above the ceiling (branch-free, as movedTooFar).
  bool outOfBounds(Eigen::Index i) const {
    const double z = particles_.position(2, i);
    return (particles_.fixed[static_cast<std::size_t>(i)] == 0) & ((z < particles_.floor) | (z > particles_.ceiling));
  }
  double movedRatio(Eigen::Index i, double dt) const;  // dt |v_half| / (2 r), for the message
  void checkState(std::int64_t step_index, double dt, bool any_wrong) const;
  [[noreturn]] void fail(std::int64_t step_index, Eigen::Index particle, const std::string& what) const;

  Particles& particles_;
  std::shared_ptr<ContactLaw> law_;  // told the step before each evaluation (setTimeStep)
  DemSettings settings_;
  NeighbourList neighbours_;
  Eigen::Matrix3Xd half_velocity_, half_angular_velocity_;
  std::vector<ContactAccumulator> thread_forces_;
  // Block t (thread t) evaluates pairs [pair_cuts_[t], pair_cuts_[t + 1]) and
  // walls [wall_cuts_[t], wall_cuts_[t + 1]), which write the columns
  // touched_[t] of its buffer; cut after each rebuild (and restored).
  std::vector<std::size_t> pair_cuts_, wall_cuts_;
  std::vector<ItemRange> touched_;
  ContactStatistics statistics_;
  DemPhaseTimes phase_times_;
};

}  // namespace bedload
