// Particles: the DEM state as structure of arrays, with the scene it lives in.
//
// Vectors are columns of Eigen::Matrix3Xd (x, y, z contiguous per particle),
// scalars are std::vectors, so that loops over particles stream through memory
// and vectorise. Fixed particles (the rough bottom, `fixed = 1`) have zero
// inverse mass and inertia: they never move but take part in contacts.
//
// Domain: periodic in x and y with lengths (L_x, L_y), open in z, with
// optional flat walls. Positions are wrapped into [0, L) when the neighbour
// list is rebuilt; between rebuilds a particle may sit up to half the Verlet
// skin outside the box (see NeighbourList).
//
// The stage that produces the particles (a bed, a collision set-up) states
// the scene before the run: the box, the walls and the classes with the number
// of members each will have, so that a contact law can size its constants (a
// stiffness from the bed's weight, say) and the runtime its time step before a
// particle exists.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"

namespace bedload {

struct BEDLOAD_API ParticleClass {
  std::string name;       // "small", "large", "bottom", ...
  double diameter = 0.0;  // m
  double density = 0.0;   // kg/m^3
  bool fixed = false;     // members never move
  std::size_t planned_count = 0;  // members the producing stage will add (known before the run)

  double volume() const;  // pi d^3 / 6
  double mass() const { return density * volume(); }
  double inverseMass() const { return fixed ? 0.0 : 1.0 / mass(); }  // 0 for a fixed sphere
};

// A flat wall: the plane through `point` with unit `normal` pointing into the grains.
struct BEDLOAD_API Wall {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

struct BEDLOAD_API PeriodicBox {
  double length_x = 0.0;
  double length_y = 0.0;
  double area() const { return length_x * length_y; }
};

// Per-particle arrays held outside Particles (a force stage's, say) follow
// its reorders through a listener: called with the order, new index k taking
// the particle that was at order[k]. Not copied with the particles (a copy
// has no one holding arrays of its order).
using ParticleOrder = std::vector<std::int32_t>;
class BEDLOAD_API ReorderListeners {
 public:
  ReorderListeners() = default;
  ReorderListeners(const ReorderListeners&) {}
  ReorderListeners& operator=(const ReorderListeners&) { return *this; }
  void add(std::function<void(const ParticleOrder&)> listener) { listeners_.push_back(std::move(listener)); }
  void notify(const ParticleOrder& order) const {
    for (const auto& listener : listeners_) listener(order);
  }

 private:
  std::vector<std::function<void(const ParticleOrder&)>> listeners_;
};

// values[order[k]] to place k, for k < order.size() (a gather: a permutation,
// or the entries kept of a longer array); of columns for a matrix.
template <class T, class Index>
void permuteByOrder(std::vector<T>& values, const std::vector<Index>& order) {
  std::vector<T> permuted(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) permuted[k] = values[static_cast<std::size_t>(order[k])];
  values = std::move(permuted);
}
template <class Derived, class Index>
void permuteColumnsByOrder(Eigen::PlainObjectBase<Derived>& values, const std::vector<Index>& order) {
  Derived permuted(values.rows(), static_cast<Eigen::Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k)
    permuted.col(static_cast<Eigen::Index>(k)) = values.col(static_cast<Eigen::Index>(order[k]));
  values.derived().swap(permuted);
}
// A per-particle array (an entry or a column per particle) put in `order`
// like the particles; one of another length (not sized yet) is left as it is.
template <class Values>
void followOrder(Values& values, const ParticleOrder& order) {
  if constexpr (requires { values.cols(); }) {
    if (values.cols() == static_cast<Eigen::Index>(order.size())) permuteColumnsByOrder(values, order);
  } else if (values.size() == order.size()) {
    permuteByOrder(values, order);
  }
}

class BEDLOAD_API Particles : public PortData {
 public:
  static constexpr std::string_view type_name = "particles";
  std::string_view typeName() const override { return type_name; }

  // --- the scene, known at construction (before the run) ---
  PeriodicBox box;
  std::vector<Wall> walls;
  std::vector<ParticleClass> classes;
  // Heights no mobile particle can reach in a sound run (m): below the rough
  // bottom, far above the free surface. The DEM stops the run when one does.
  double floor = -std::numeric_limits<double>::infinity();
  double ceiling = std::numeric_limits<double>::infinity();

  // --- per-particle state, filled when the producing stage initialises ---
  Eigen::Matrix3Xd position, velocity, angular_velocity;
  Eigen::Matrix3Xd force, torque;                    // total of the last force evaluation
  Eigen::Matrix3Xd external_force, external_torque;  // added to by force stages each step, cleared by the DEM
  Eigen::Matrix3Xd fluid_drag;                       // the drag part of external_force (for averages)
  std::vector<double> radius, mass, inverse_mass, inverse_inertia;
  std::vector<int> class_index;
  std::vector<std::uint8_t> fixed;
  std::vector<std::int64_t> id;

  std::size_t size() const { return radius.size(); }
  std::size_t mobileCount() const;
  // The smallest diameter of the classes (m; infinity without classes).
  double smallestDiameter() const;
  // The largest diameter of the classes (m; 0 without classes).
  double largestDiameter() const;
  int addClass(ParticleClass particle_class);
  // Appends a sphere of class `class_index` without spin; returns its index. Ids are 0, 1, 2, ...
  std::size_t add(int class_index, const Eigen::Vector3d& position,
                  const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());
  // Appends one sphere per column of `positions` (one resize for all of them).
  void addMany(int class_index, const Eigen::Matrix3Xd& positions,
               const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());
  // Kinetic energy of translation and rotation of the mobile particles (J).
  double kineticEnergy() const;
  // Wraps x and y into [0, L).
  void wrapIntoBox();
  // Lowest centre of a fixed particle (+infinity without any).
  double lowestFixedHeight() const;
  // Puts the particles in `order` (new index k: the particle at order[k]),
  // every per-particle array and those of the listeners; ids stay with their
  // particles. The DEM reorders its grains in space so that neighbours sit
  // close in memory; a stage that keeps its own per-particle arrays listens.
  void reorder(const ParticleOrder& order);
  ReorderListeners reorder_listeners;
  // Bytes held by the per-particle arrays.
  std::size_t memoryBytes() const;
  // Every per-particle array; restoring checks the particle count against this scene's.
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in) override;
};

}  // namespace bedload
