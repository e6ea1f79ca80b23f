#include "fluid_forces.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "bedload/core/thread_blocks.hpp"
#include "bedload/dem/engine.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

ParamDecl FluidForces::validParams() {
  ParamDecl decl("Drag and buoyancy of the 1-D fluid on every sphere, and the momentum exchange back to the fluid");
  decl.addReference("drag", Kind::DragClosure, "drag closure");
  decl.addChoice("buoyancy", {"bed_normal", "full"},
                 "bed_normal: rho_f V |g| cos(a) e_z (the paper's); full: -rho_f V g")
      .defaultValue(std::string("bed_normal"));
  decl.addChoice("hindrance", {"local", "imposed"}, "solid fraction seen by the drag: local, or imposed_solid_fraction")
      .defaultValue(std::string("local"));
  decl.addDouble("imposed_solid_fraction", "phi for `hindrance: imposed`").unit("1").defaultValue(0.0).atLeast(0.0)
      .lessThan(0.74);
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).atLeast(0.0);
  decl.addDouble("slope", "tan(a) of the bed").unit("1").defaultValue(0.1).atLeast(0.0);
  return decl;
}

Ports FluidForces::ports() {
  return Ports()
      .input<Particles>("particles", "the spheres (their external force is set)")
      .input<FluidProfile>("fluid", "the fluid velocity and grid (a lagged edge from the fluid)")
      .output<DragExchange>("exchange", "momentum given to the grains per fluid cell, for the fluid");
}

FluidForces::FluidForces(const ParamSet& params)
    : drag_(params.reference<DragClosure>("drag")),
      full_buoyancy_(params.getString("buoyancy") == "full"),
      imposed_hindrance_(params.getString("hindrance") == "imposed"),
      imposed_solid_fraction_(params.getDouble("imposed_solid_fraction")),
      gravity_(params.getDouble("gravity")),
      slope_(params.getDouble("slope")) {
  exchange_ = provide<DragExchange>("exchange");
}

void FluidForces::initialize(RunContext&) {
  particles_ = &input<Particles>("particles");
  fluid_ = &input<FluidProfile>("fluid");
  exchange_->area = particles_->box.area();
  const Eigen::Vector3d gravity = slopeGravity(gravity_, slope_);
  buoyancy_per_volume_ = full_buoyancy_ ? Eigen::Vector3d(-fluid_->density * gravity)
                                        : Eigen::Vector3d(0.0, 0.0, -fluid_->density * gravity.z());
}

// Each sphere's place on the fluid grid (its volume inside the domain), and the cells' solid fraction.
void FluidForces::placeSpheres() {
  const Particles& p = *particles_;
  placement_.resize(p.size());
  std::vector<double>& phi = exchange_->solid_fraction;
  std::fill(phi.begin(), phi.end(), 0.0);
  std::vector<double>* out[] = {&phi};
  depositInBlocks(volume_deposits_, out, [&](std::size_t i, ColumnIntegrals::Deposit& deposit) {
    placement_[i] = column_->place(p.position(2, static_cast<Eigen::Index>(i)), p.radius[i]);
    deposit.add(placement_[i], 1.0);
  });
  for (std::size_t k = 0; k < phi.size(); ++k) phi[k] /= exchange_->area * fluid_->grid.height(k);
}

// visit(i, deposit) for every sphere, split between the threads in contiguous
// blocks, each with its own deposit; the deposits are added to `out` in block
// order (the same values for a given thread count).
template <class Visit>
void FluidForces::depositInBlocks(std::vector<ColumnIntegrals::Deposit>& deposits, std::vector<double>* const* out,
                                  Visit&& visit) const {
#pragma omp parallel num_threads(static_cast<int>(deposits.size()))
  {
    ColumnIntegrals::Deposit& deposit = deposits[static_cast<std::size_t>(omp_get_thread_num())];
    const ItemRange share = threadShare(placement_.size());
    for (std::size_t i = share.begin; i < share.end; ++i) visit(i, deposit);
  }
  for (auto& deposit : deposits) deposit.finish(out);
}

// sum_k q_k w_pk: the profile q averaged over sphere p.
double FluidForces::averageOver(const ColumnIntegrals::Moments& profile, std::size_t i) const {
  return column_->integrate(profile, placement_[i]) / placement_[i].volume;
}

// The grid and the per-thread deposits follow the fluid's grid (which the
// fluid may build in its own initialize, after this one) and the thread count.
void FluidForces::fitToGrid() {
  if (exchange_->solid_fraction.size() != fluid_->grid.cells()) exchange_->resize(fluid_->grid.cells());
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (column_ && column_->cells() == fluid_->grid.cells() && volume_deposits_.size() == threads) return;
  column_.emplace(fluid_->grid);
  volume_deposits_.clear(), exchange_deposits_.clear();  // they refer to the column
  volume_deposits_.resize(threads, ColumnIntegrals::Deposit(*column_, 1));
  exchange_deposits_.resize(threads, ColumnIntegrals::Deposit(*column_, 2));
}

// u_p, phi_p and |u_p e_x - v_p| of every sphere; beta_p from the closure.
void FluidForces::sampleFluid() {
  const Particles& p = *particles_;
  const auto velocity = column_->moments(fluid_->velocity);
  const auto solid_fraction = column_->moments(exchange_->solid_fraction);
  const std::size_t n = p.size();
  speed_.resize(n), diameter_.resize(n), phi_.resize(n), beta_.resize(n), fluid_velocity_.resize(n);
  // Each particle on its own (no sums across particles): any thread count gives the same values.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const bool wet = isWet(i);
    const double phi = wet ? averageOver(solid_fraction, i) : 0.0;
    fluid_velocity_[i] = wet ? averageOver(velocity, i) : 0.0;
    speed_[i] = slip(i).norm();
    diameter_[i] = 2.0 * p.radius[i];
    phi_[i] = std::min(imposed_hindrance_ ? imposed_solid_fraction_ : phi, 0.74);
  }
  drag_->dragFactors(speed_, diameter_, phi_, {fluid_->density, fluid_->kinematic_viscosity}, beta_);
}

// The drag and buoyancy of every sphere into its external force (the one place
// it is written), and the drag's momentum and coefficient into the exchange.
void FluidForces::applyForces(double dt) {
  Particles& p = *particles_;
  std::vector<double>* out[] = {&exchange_->momentum, &exchange_->drag_coefficient};
  depositInBlocks(exchange_deposits_, out, [&](std::size_t i, ColumnIntegrals::Deposit& deposit) {
    const auto c = static_cast<Eigen::Index>(i);
    if (!isWet(i)) {
      p.fluid_drag.col(c).setZero();
      p.external_force.col(c).setZero();
      return;
    }
    const double beta = beta_[i];
    p.fluid_drag.col(c) = beta * slip(i);
    const double volume = p.classes[static_cast<std::size_t>(p.class_index[i])].volume();
    p.external_force.col(c) = p.fluid_drag.col(c) + volume * buoyancy_per_volume_;
    const double volume_inside = placement_[i].volume;  // w_pk = V_pk / V_p (wet)
    deposit.add<2>(placement_[i], {p.fluid_drag(0, c) * dt / volume_inside, beta * dt / volume_inside});
  });
}

void FluidForces::execute(RunContext& context) {
  const double dt = context.nodeTimeStep();
  fitToGrid();
  placeSpheres();
  sampleFluid();
  applyForces(dt);
  deliverCorrection(dt);
  // The ledger counts the drag given to the grains (summed in particle order).
  const Particles& p = *particles_;
  for (std::size_t i = 0; i < p.size(); ++i) exchange_->given_total += p.fluid_drag(0, static_cast<Eigen::Index>(i)) * dt;
  exchange_->elapsed += dt;
}

// Hands the fluid's correction of each cell to its grains, in proportion to w_pk beta_p.
void FluidForces::deliverCorrection(double dt) {
  const auto& owed = exchange_->correction;
  if (std::all_of(owed.begin(), owed.end(), [](double value) { return value == 0.0; })) return;  // between solves
  std::vector<double> weight_sum(owed.size(), 0.0), per_weight(owed.size(), 0.0);
  std::vector<double>* out[] = {&weight_sum};
  depositInBlocks(volume_deposits_, out, [&](std::size_t i, ColumnIntegrals::Deposit& deposit) {
    if (isWet(i)) deposit.add(placement_[i], beta_[i] / placement_[i].volume);
  });
  for (std::size_t k = 0; k < owed.size(); ++k)
    if (weight_sum[k] > 0.0) per_weight[k] = owed[k] / weight_sum[k];
  const auto correction = column_->moments(per_weight);
  Particles& p = *particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!isWet(i)) continue;
    const double extra = beta_[i] * averageOver(correction, i) / dt;
    p.fluid_drag(0, static_cast<Eigen::Index>(i)) += extra;
    p.external_force(0, static_cast<Eigen::Index>(i)) += extra;
  }
  for (std::size_t k = 0; k < weight_sum.size(); ++k)
    if (weight_sum[k] > 0.0) exchange_->correction[k] = 0.0;  // delivered; kept where no grain can take it
}

void registerStageFluidForces(Registrar& registrar) { registerType<FluidForces>(registrar); }

}  // namespace bedload::plugins
