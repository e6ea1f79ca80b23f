#include "bedload/data/particles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bedload/core/memory_bytes.hpp"
#include "bedload/io/state_archive.hpp"

namespace bedload {

namespace {

double wrap(double x, double length) {
  if (length <= 0.0) return x;
  const double wrapped = x - length * std::floor(x / length);
  return wrapped >= length ? 0.0 : wrapped;  // rounding of x slightly below 0
}

}  // namespace

double ParticleClass::volume() const { return std::numbers::pi * diameter * diameter * diameter / 6.0; }

int Particles::addClass(ParticleClass particle_class) {
  if (!(particle_class.diameter > 0.0) || !(particle_class.density > 0.0))
    throw std::invalid_argument("particle class '" + particle_class.name + "' needs a positive diameter and density");
  classes.push_back(std::move(particle_class));
  return static_cast<int>(classes.size()) - 1;
}

std::size_t Particles::add(int class_id, const Eigen::Vector3d& at, const Eigen::Vector3d& initial_velocity) {
  addMany(class_id, at, initial_velocity);
  return size() - 1;
}

void Particles::addMany(int class_id, const Eigen::Matrix3Xd& at, const Eigen::Vector3d& initial_velocity) {
  const ParticleClass& particle_class = classes.at(static_cast<std::size_t>(class_id));
  const double r = 0.5 * particle_class.diameter;
  const double m = particle_class.mass();
  const Eigen::Index old_count = position.cols(), added = at.cols();
  for (auto* matrix :
       {&position, &velocity, &angular_velocity, &force, &torque, &external_force, &external_torque, &fluid_drag}) {
    matrix->conservativeResize(3, old_count + added);
    matrix->rightCols(added).setZero();
  }
  position.rightCols(added) = at;
  if (!particle_class.fixed) velocity.rightCols(added).colwise() = initial_velocity;
  const auto count = static_cast<std::size_t>(added);
  radius.insert(radius.end(), count, r);
  mass.insert(mass.end(), count, m);
  inverse_mass.insert(inverse_mass.end(), count, particle_class.inverseMass());
  inverse_inertia.insert(inverse_inertia.end(), count, particle_class.fixed ? 0.0 : 1.0 / (0.4 * m * r * r));
  class_index.insert(class_index.end(), count, class_id);
  fixed.insert(fixed.end(), count, particle_class.fixed ? 1 : 0);
  for (std::size_t k = 0; k < count; ++k) id.push_back(static_cast<std::int64_t>(id.size()));
}

std::size_t Particles::mobileCount() const {
  std::size_t count = 0;
  for (const auto flag : fixed) count += flag == 0 ? 1 : 0;
  return count;
}

double Particles::smallestDiameter() const {
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& particle_class : classes) smallest = std::min(smallest, particle_class.diameter);
  return smallest;
}

double Particles::largestDiameter() const {
  double largest = 0.0;
  for (const auto& particle_class : classes) largest = std::max(largest, particle_class.diameter);
  return largest;
}

double Particles::kineticEnergy() const {
  double energy = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (fixed[i] != 0) continue;
    const auto c = static_cast<Eigen::Index>(i);
    energy += 0.5 * mass[i] * velocity.col(c).squaredNorm() +
              0.5 / inverse_inertia[i] * angular_velocity.col(c).squaredNorm();
  }
  return energy;
}

void Particles::wrapIntoBox() {
  for (Eigen::Index i = 0; i < position.cols(); ++i) {
    position(0, i) = wrap(position(0, i), box.length_x);
    position(1, i) = wrap(position(1, i), box.length_y);
  }
}

std::size_t Particles::memoryBytes() const {
  return heldBytes(position, velocity, angular_velocity, force, torque, external_force, external_torque, fluid_drag) +
         heldBytes(radius, mass, inverse_mass, inverse_inertia) + heldBytes(class_index, fixed, id);
}

double Particles::lowestFixedHeight() const {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < size(); ++i)
    if (fixed[i] != 0) lowest = std::min(lowest, position(2, static_cast<Eigen::Index>(i)));
  return lowest;
}

namespace {

// Visits every per-particle array with its name (one list for saving and restoring).
template <class Self, class Visit>
void forEachArray(Self& p, Visit&& visit) {
  visit("position", p.position);
  visit("velocity", p.velocity);
  visit("angular_velocity", p.angular_velocity);
  visit("force", p.force);
  visit("torque", p.torque);
  visit("external_force", p.external_force);
  visit("external_torque", p.external_torque);
  visit("fluid_drag", p.fluid_drag);
  visit("radius", p.radius);
  visit("mass", p.mass);
  visit("inverse_mass", p.inverse_mass);
  visit("inverse_inertia", p.inverse_inertia);
  visit("class_index", p.class_index);
  visit("fixed", p.fixed);
  visit("id", p.id);
}

}  // namespace

void Particles::saveState(const StateWriter& out) const {
  forEachArray(*this, [&out](const char* name, const auto& values) { out.put(name, values); });
}

namespace {

template <class T>
std::size_t entries(const std::vector<T>& values) { return values.size(); }
std::size_t entries(const Eigen::Matrix3Xd& values) { return static_cast<std::size_t>(values.cols()); }

}  // namespace

// Every array holds one entry per particle and every class index names a class, before any stage indexes by them.
void Particles::restoreState(const StateReader& in) {
  const std::size_t n = size();
  in.expectLength("id", "particles", n);
  forEachArray(*this, [&in, n](const char* name, auto& values) {
    in.get(name, values);
    if (entries(values) != n)
      throw CheckpointError("checkpoint particles: " + std::string(name) + " holds " + std::to_string(entries(values)) +
                            " entries for " + std::to_string(n) + " particles (damaged)");
  });
  for (std::size_t i = 0; i < n; ++i)
    if (class_index[i] < 0 || static_cast<std::size_t>(class_index[i]) >= classes.size())
      throw CheckpointError("checkpoint particles: particle " + std::to_string(i) + " has class index " +
                            std::to_string(class_index[i]) + ", the scene has " + std::to_string(classes.size()) +
                            " classes (damaged)");
}

void Particles::reorder(const ParticleOrder& order) {
  if (order.size() != size())
    throw std::logic_error("Particles::reorder: an order of " + std::to_string(order.size()) + " for " +
                           std::to_string(size()) + " particles");
  forEachArray(*this, [&order](const char*, auto& values) { followOrder(values, order); });
  reorder_listeners.notify(order);
}

}  // namespace bedload
