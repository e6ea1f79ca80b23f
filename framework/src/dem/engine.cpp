#include "bedload/dem/engine.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <sstream>
#include <string>

#include "bedload/core/diagnostics.hpp"
#include "bedload/core/memory_bytes.hpp"
#include "bedload/core/thread_blocks.hpp"

namespace bedload {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTouchingPairWork = 5.0;  // see the header
double seconds(Clock::duration duration) { return std::chrono::duration<double>(duration).count(); }

// Particles per tile: the dozen arrays a step's passes read and write stay in
// the core's L2 cache from one pass to the next over a tile (12 KB each).
constexpr Eigen::Index kTileColumns = 512;

// body(first, count) on one contiguous block of particles per thread, tile by
// tile, so that the block's array expressions vectorise and each array comes
// from memory once per step; elementwise, so any thread count gives the same
// values. True when the body returned true on any tile.
template <class Body>
bool anyOfBlocks(Eigen::Index n, Body&& body) {
  bool any = false;
#pragma omp parallel reduction(|| : any)
  {
    const ItemRange share = threadShare(static_cast<std::size_t>(n));
    const auto end = static_cast<Eigen::Index>(share.end);
    for (auto first = static_cast<Eigen::Index>(share.begin); first < end; first += kTileColumns)
      any = body(first, std::min(kTileColumns, end - first)) || any;
  }
  return any;
}

template <class Body>
void forEachBlock(Eigen::Index n, Body&& body) {
  anyOfBlocks(n, [&](Eigen::Index first, Eigen::Index count) {
    body(first, count);
    return false;
  });
}

// A tile's 1/m and 1/I, each repeated for x, y and z, so that the kicks run
// over the interleaved 3 x N arrays as flat ones (without the shuffles that a
// per-particle factor costs).
struct TileInverses {
  alignas(64) double mass[3 * kTileColumns];
  alignas(64) double inertia[3 * kTileColumns];

  TileInverses(const Particles& p, Eigen::Index first, Eigen::Index count) {
    for (Eigen::Index i = 0; i < count; ++i)
      for (Eigen::Index a = 0; a < 3; ++a) {
        mass[3 * i + a] = p.inverse_mass[static_cast<std::size_t>(first + i)];
        inertia[3 * i + a] = p.inverse_inertia[static_cast<std::size_t>(first + i)];
      }
  }
};

// Columns [first, first + count): out = base + scale * vectors / (mass or
// inertia), the inverse given per axis from the tile's first column.
void kick(Eigen::Matrix3Xd& out, const Eigen::Matrix3Xd& base, double scale, const Eigen::Matrix3Xd& vectors,
          const double* inverse_per_axis, Eigen::Index first, Eigen::Index count) {
  double* const o = out.data() + 3 * first;
  const double* const b = base.data() + 3 * first;
  const double* const v = vectors.data() + 3 * first;
#pragma omp simd
  for (Eigen::Index k = 0; k < 3 * count; ++k) o[k] = b[k] + scale * (v[k] * inverse_per_axis[k]);
}

// Whether columns [first, first + count) of every array are finite, in one
// vectorised pass: x * 0 is 0 for a finite x and NaN for an infinite or NaN
// one, and the comparisons are or-ed (no chain of dependent additions).
bool finiteColumns(std::span<const Eigen::Matrix3Xd* const> arrays, Eigen::Index first, Eigen::Index count) {
  int broken = 0;
  for (const Eigen::Matrix3Xd* array : arrays) {
    const double* values = array->data() + 3 * first;
    const Eigen::Index size = 3 * count;
#pragma omp simd reduction(| : broken)
    for (Eigen::Index k = 0; k < size; ++k) broken |= values[k] * 0.0 != 0.0 ? 1 : 0;
  }
  return broken == 0;
}

std::string describe(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

}  // namespace

Eigen::Vector3d slopeGravity(double magnitude, double slope) {
  const double angle = std::atan(slope);
  return magnitude * Eigen::Vector3d(std::sin(angle), 0.0, -std::cos(angle));
}

double smallestContactTime(const Particles& scene, const ContactLaw& law, double impact_velocity) {
  double smallest = std::numeric_limits<double>::infinity();
  const auto massOf = [](const ParticleClass& c) { return c.fixed ? kInfiniteMass : c.mass(); };
  for (const auto& a : scene.classes) {
    if (a.fixed) continue;
    for (const auto& b : scene.classes)
      smallest = std::min(smallest, law.binaryContactTime(0.5 * a.diameter, massOf(a), 0.5 * b.diameter, massOf(b),
                                                          impact_velocity));
    if (!scene.walls.empty())
      smallest = std::min(smallest, law.binaryContactTime(0.5 * a.diameter, massOf(a),
                                                          std::numeric_limits<double>::infinity(), kInfiniteMass,
                                                          impact_velocity));
  }
  return smallest;
}

DemEngine::DemEngine(Particles& particles, std::shared_ptr<ContactLaw> law, DemSettings settings)
    : particles_(particles), law_(std::move(law)), settings_(settings), neighbours_(settings.skin, settings.skin_lookahead, law_->historySize()) {}

void DemEngine::initialize() {
  neighbours_.checkScene(particles_);
  neighbours_.update(particles_, 0.0, true);
  half_velocity_ = particles_.velocity;
  half_angular_velocity_ = particles_.angular_velocity;
  thread_forces_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  cutPairBlocks();
  evaluateForces();
}

void DemEngine::step(double dt, std::int64_t step_index) {
  const auto start = Clock::now();
  if (!advance(dt)) checkFinite(step_index, "at the start of the step (set by another stage or restored)", true);
  const auto search_start = Clock::now();
  if (neighbours_.update(particles_, dt)) {
    if (settings_.reorder_interval > 0 && neighbours_.rebuildCount() % settings_.reorder_interval == 0) reorderInSpace();
    cutPairBlocks();
  }
  const auto search_end = Clock::now();
  law_->setTimeStep(dt);
  evaluateContacts(dt);
  const auto forces_end = Clock::now();
  const bool any_wrong = finishStep(dt);
  checkState(step_index, dt, any_wrong);
  phase_times_.neighbour_search += seconds(search_end - search_start);
  phase_times_.contact_forces += seconds(forces_end - search_end);
  phase_times_.integration += seconds(Clock::now() - start) - seconds(forces_end - search_start);
}

std::size_t DemEngine::memoryBytes() const {
  std::size_t bytes = particles_.memoryBytes() + neighbours_.memoryBytes() +
                      heldBytes(half_velocity_, half_angular_velocity_);
  for (const auto& buffer : thread_forces_) bytes += heldBytes(buffer.force, buffer.torque);
  return bytes;
}

// The first half kick, the drift, the estimate of v(t + dt) with the old
// forces for the dashpots (independent of the neighbour list) and the start
// of the new forces (startForces), in one pass that first checks that the
// state and the external loads are finite. A block that is not is left as
// it was, for checkFinite to name the particle; false then.
bool DemEngine::advance(double dt) {
  Particles& p = particles_;
  const double half_dt = 0.5 * dt;
  half_velocity_.resize(3, p.position.cols());
  half_angular_velocity_.resize(3, p.position.cols());
  reserveBaseForces();
  const Eigen::Matrix3Xd* const checked[] = {&p.position, &p.velocity, &p.angular_velocity, &p.external_force,
                                             &p.external_torque};
  return !anyOfBlocks(p.position.cols(), [&](Eigen::Index b, Eigen::Index m) {
    if (!finiteColumns(checked, b, m)) return true;
    const TileInverses inverse(p, b, m);
    kick(half_velocity_, p.velocity, half_dt, p.force, inverse.mass, b, m);
    kick(half_angular_velocity_, p.angular_velocity, half_dt, p.torque, inverse.inertia, b, m);
    p.position.middleCols(b, m) += dt * half_velocity_.middleCols(b, m);
    kick(p.velocity, half_velocity_, half_dt, p.force, inverse.mass, b, m);
    kick(p.angular_velocity, half_angular_velocity_, half_dt, p.torque, inverse.inertia, b, m);
    startForces(b, m);
    return false;
  });
}

// Right after a rebuild (the list's cells are those of the current
// positions): the particles, the neighbour list and the step's own arrays
// (the half-step velocities, block 0's buffer, which holds m g + F_ext) in
// space-filling order. The other blocks' buffers are zeroed where they write.
void DemEngine::reorderInSpace() {
  const ParticleOrder order = neighbours_.spatialOrder();
  particles_.reorder(order);
  neighbours_.followReorder(order);
  ContactAccumulator& base = thread_forces_.front();
  followOrder(half_velocity_, order), followOrder(half_angular_velocity_, order);
  followOrder(base.force, order), followOrder(base.torque, order);
}

// Each block of the pair and wall lists into its own buffer (one block per
// thread; a team smaller than asked for takes the blocks of the missing
// threads too). Block 0 adds to the loads startForces put in its buffer; the
// others' buffers are zeroed only on the columns their contacts write (a block
// of the bidisperse bed's list touches 58 % of the spheres).
void DemEngine::evaluateContacts(double dt) {
  Particles& p = particles_;
  const ContactKinematics state{p, p.velocity, p.angular_velocity, half_velocity_, half_angular_velocity_, dt};
  ContactPairs& pairs = neighbours_.pairs();
  WallContacts& walls = neighbours_.wallContacts();
  const auto n = static_cast<Eigen::Index>(p.size());
  const std::size_t blocks = thread_forces_.size();
#pragma omp parallel num_threads(static_cast<int>(blocks))
  for (auto b = static_cast<std::size_t>(omp_get_thread_num()); b < blocks;
       b += static_cast<std::size_t>(omp_get_num_threads())) {
    ContactAccumulator& out = thread_forces_[b];
    if (b > 0) {
      if (out.force.cols() != n) out.force.resize(3, n), out.torque.resize(3, n);
      const auto first = static_cast<Eigen::Index>(touched_[b].begin);
      const auto count = static_cast<Eigen::Index>(touched_[b].size());
      out.force.middleCols(first, count).setZero();
      out.torque.middleCols(first, count).setZero();
    }
    out.statistics = {};
    law_->addPairForces(state, pairs, pair_cuts_[b], pair_cuts_[b + 1], out);
    law_->addWallForces(state, walls, wall_cuts_[b], wall_cuts_[b + 1], out);
  }
  statistics_ = {};
  for (const auto& out : thread_forces_) statistics_.merge(out.statistics);
}

// The blocks of the pair list, of equal work (see the header): a serial pass
// over the list's history at each rebuild.
void DemEngine::cutPairBlocks() {
  const ContactPairs& pairs = neighbours_.pairs();
  const std::size_t blocks = thread_forces_.size(), count = pairs.size();
  const auto work = [&](std::size_t c) {
    const bool touching = pairs.history.rows() > 0 && pairs.history.col(static_cast<Eigen::Index>(c)).squaredNorm() > 0.0;
    return touching ? 1.0 + kTouchingPairWork : 1.0;
  };
  double total = 0.0;
  for (std::size_t c = 0; c < count; ++c) total += work(c);
  pair_cuts_.assign(blocks + 1, count);
  pair_cuts_[0] = 0;
  double done = 0.0;
  std::size_t block = 1;
  for (std::size_t c = 0; c < count && block < blocks; ++c) {
    done += work(c);
    while (block < blocks && done >= total * static_cast<double>(block) / static_cast<double>(blocks))
      pair_cuts_[block++] = c + 1;
  }
  describeBlocks();
}

// From the pair cuts: each block's share of the wall list (equal counts) and
// the columns its contacts write (from its smallest to its largest sphere).
void DemEngine::describeBlocks() {
  const ContactPairs& pairs = neighbours_.pairs();
  const WallContacts& walls = neighbours_.wallContacts();
  const std::size_t blocks = thread_forces_.size();
  wall_cuts_.resize(blocks + 1);
  for (std::size_t b = 0; b <= blocks; ++b) wall_cuts_[b] = walls.size() * b / blocks;
  touched_.assign(blocks, ItemRange{});
  for (std::size_t b = 0; b < blocks; ++b) {
    std::size_t lowest = particles_.size(), highest = 0;
    const auto include = [&](std::int32_t i) {
      lowest = std::min(lowest, static_cast<std::size_t>(i));
      highest = std::max(highest, static_cast<std::size_t>(i) + 1);
    };
    for (std::size_t c = pair_cuts_[b]; c < pair_cuts_[b + 1]; ++c) include(pairs.first[c]), include(pairs.second[c]);
    for (std::size_t w = wall_cuts_[b]; w < wall_cuts_[b + 1]; ++w) include(walls.particle[w]);
    if (lowest < highest) touched_[b] = {lowest, highest};
  }
}

void DemEngine::reserveBaseForces() {
  ContactAccumulator& base = thread_forces_.front();
  const Eigen::Index n = particles_.position.cols();
  if (base.force.cols() != n) base.force.resize(3, n), base.torque.resize(3, n);
}

// Block 0's buffer on columns [b, b + m) before its contacts: m g + F_ext and
// T_ext. The external loads are an accumulating port: force stages add to them
// before each step, and the engine, their owner, clears them here, once used.
void DemEngine::startForces(Eigen::Index b, Eigen::Index m) {
  Particles& p = particles_;
  ContactAccumulator& base = thread_forces_.front();
  const Eigen::Map<const Eigen::RowVectorXd> mass(p.mass.data() + b, m);
  base.force.middleCols(b, m) = p.external_force.middleCols(b, m);
  base.force.middleCols(b, m).noalias() += settings_.gravity * mass;  // the outer product, without a temporary
  base.torque.middleCols(b, m) = p.external_torque.middleCols(b, m);
  p.external_force.middleCols(b, m).setZero();
  p.external_torque.middleCols(b, m).setZero();
}

// The particles take block 0's buffer as their force and torque (a swap: the
// old arrays become the buffer startForces fills at the next step).
void DemEngine::takeBaseForces() {
  particles_.force.swap(thread_forces_.front().force);
  particles_.torque.swap(thread_forces_.front().torque);
}

// F += the other blocks' buffers, in block order (deterministic), on columns [b, b + m).
void DemEngine::addOtherBlocks(Eigen::Index b, Eigen::Index m) {
  Particles& p = particles_;
  for (std::size_t k = 1; k < thread_forces_.size(); ++k) {
    const Eigen::Index first = std::max(b, static_cast<Eigen::Index>(touched_[k].begin));
    const Eigen::Index last = std::min(b + m, static_cast<Eigen::Index>(touched_[k].end));
    if (first >= last) continue;
    p.force.middleCols(first, last - first) += thread_forces_[k].force.middleCols(first, last - first);
    p.torque.middleCols(first, last - first) += thread_forces_[k].torque.middleCols(first, last - first);
  }
}

// The forces of the initial state (no step).
void DemEngine::evaluateForces() {
  reserveBaseForces();
  forEachBlock(particles_.position.cols(), [&](Eigen::Index b, Eigen::Index m) { startForces(b, m); });
  law_->setTimeStep(0.0);  // no step yet: the law's continuous-time constants
  evaluateContacts(0.0);
  takeBaseForces();
  forEachBlock(particles_.position.cols(), [&](Eigen::Index b, Eigen::Index m) { addOtherBlocks(b, m); });
}

// The forces, the second half kick and the state checks of the step, in one
// pass; true when some particle fails a check (checkState names it).
bool DemEngine::finishStep(double dt) {
  Particles& p = particles_;
  const double half_dt = 0.5 * dt;
  const Eigen::Matrix3Xd* const state[] = {&p.position, &p.velocity, &p.angular_velocity};
  takeBaseForces();
  return anyOfBlocks(p.position.cols(), [&](Eigen::Index b, Eigen::Index m) {
    addOtherBlocks(b, m);
    const TileInverses inverse(p, b, m);
    kick(p.velocity, half_velocity_, half_dt, p.force, inverse.mass, b, m);
    kick(p.angular_velocity, half_angular_velocity_, half_dt, p.torque, inverse.inertia, b, m);
    return !finiteColumns(state, b, m) || anyBeyondLimits(b, m, dt);
  });
}

void DemEngine::fail(std::int64_t step_index, Eigen::Index particle, const std::string& what) const {
  const Particles& p = particles_;
  throw SimulationError("DEM step " + std::to_string(step_index) + ": particle " +
                        std::to_string(p.id[static_cast<std::size_t>(particle)]) + " at " +
                        describe(p.position.col(particle)) + " " + what);
}

void DemEngine::checkFinite(std::int64_t step_index, const char* when, bool with_external) const {
  const Particles& p = particles_;
  const Eigen::Matrix3Xd* const arrays[] = {&p.position, &p.velocity, &p.angular_velocity, &p.external_force,
                                            &p.external_torque};
  const std::span<const Eigen::Matrix3Xd* const> checked(arrays, with_external ? std::size(arrays) : 3);
  if (!anyOfBlocks(p.position.cols(), [&](Eigen::Index b, Eigen::Index m) { return !finiteColumns(checked, b, m); }))
    return;
  const char* names[] = {"position", "velocity", "angular velocity", "external (fluid) force", "external torque"};
  for (std::size_t a = 0; a < checked.size(); ++a)
    for (Eigen::Index i = 0; i < arrays[a]->cols(); ++i)
      if (!arrays[a]->col(i).allFinite())
        fail(step_index, i, std::string("has a non-finite ") + names[a] + " " + describe(arrays[a]->col(i)) + " " + when);
}

// Whether a mobile particle of columns [b, b + m) moved too far in the step
// or is out of bounds: movedTooFar and outOfBounds have no square root, division
// or branch, so the loop vectorises.
bool DemEngine::anyBeyondLimits(Eigen::Index b, Eigen::Index m, double dt) const {
  int beyond = 0;
#pragma omp simd reduction(+ : beyond)
  for (Eigen::Index i = b; i < b + m; ++i) beyond += (movedTooFar(i, dt) | outOfBounds(i)) ? 1 : 0;
  return beyond > 0;
}

// dt |v_half| / (2 r), for the message.
double DemEngine::movedRatio(Eigen::Index i, double dt) const {
  return dt * half_velocity_.col(i).norm() / (2.0 * particles_.radius[static_cast<std::size_t>(i)]);
}

// Stops the run, naming the first particle that failed a check of finishStep, or the largest overlap.
void DemEngine::checkState(std::int64_t step_index, double dt, bool any_wrong) const {
  const Particles& p = particles_;
  if (any_wrong) {
    checkFinite(step_index, "after the step (diverged)", false);  // the step does not change the external arrays
    for (Eigen::Index i = 0; i < p.position.cols(); ++i) {
      if (movedTooFar(i, dt))
        fail(step_index, i, "moved " + std::to_string(movedRatio(i, dt)) + " of its diameter in one step (limit " +
                                std::to_string(settings_.max_step_displacement_ratio) + "), velocity " +
                                describe(half_velocity_.col(i)) + " m/s: the run is diverging");
      if (outOfBounds(i))
        fail(step_index, i, "left the domain vertically: z = " + std::to_string(p.position(2, i)) +
                                " m is outside [" + std::to_string(p.floor) + ", " + std::to_string(p.ceiling) + "] m");
    }
  }
  if (statistics_.max_overlap_ratio > settings_.max_overlap_ratio)
    fail(step_index, static_cast<Eigen::Index>(statistics_.max_overlap_particle),
         "overlaps a neighbour by " + std::to_string(statistics_.max_overlap_ratio) + " of the diameter (limit " +
             std::to_string(settings_.max_overlap_ratio) +
             "): the time step is too large for the stiffness, or the stiffness too low for the load");
}

void DemEngine::save(const StateWriter& out) const {
  neighbours_.save(out.group("neighbours"));
  const StateWriter statistics = out.group("statistics");
  statistics.put("touching", static_cast<std::int64_t>(statistics_.touching));
  statistics.put("max_overlap_ratio", statistics_.max_overlap_ratio);
  statistics.put("max_overlap_particle", static_cast<std::int64_t>(statistics_.max_overlap_particle));
  statistics.put("max_overlap", statistics_.max_overlap);
  statistics.put("elastic_energy", statistics_.elastic_energy);
  out.put("pair_cuts", pair_cuts_);
}

void DemEngine::restore(const StateReader& in) {
  // Checkpoints before the external loads accumulated held the last ones set.
  particles_.external_force.setZero();
  particles_.external_torque.setZero();
  neighbours_.restore(in.group("neighbours"), particles_);
  // The blocks were cut from the history at the last rebuild, which the steps since have changed.
  const bool saved_cuts = in.has("pair_cuts");
  if (saved_cuts) in.get("pair_cuts", pair_cuts_);
  if (saved_cuts && pair_cuts_.size() == thread_forces_.size() + 1 && pair_cuts_.back() == neighbours_.pairs().size())
    describeBlocks();
  else
    cutPairBlocks();  // another thread count, or a checkpoint of an earlier build
  const StateReader statistics = in.group("statistics");
  statistics_.touching = static_cast<std::size_t>(statistics.getInt("touching"));
  statistics_.max_overlap_ratio = statistics.getDouble("max_overlap_ratio");
  statistics_.max_overlap_particle = static_cast<std::int32_t>(statistics.getInt("max_overlap_particle"));
  statistics_.max_overlap = statistics.getDouble("max_overlap");
  statistics_.elastic_energy = statistics.getDouble("elastic_energy");
}

double DemEngine::gravitationalEnergy() const {
  const Particles& p = particles_;
  double energy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.fixed[i] == 0) energy -= p.mass[i] * settings_.gravity.dot(p.position.col(static_cast<Eigen::Index>(i)));
  return energy;
}

}  // namespace bedload
