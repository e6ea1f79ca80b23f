#include "fluid_forces.hpp"

#include <algorithm>
#include <cmath>

#include "bedload/dem/engine.hpp"
#include "bedload/dem/slice_volumes.hpp"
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

// Shares w_pk of each sphere's wet volume in the fluid cells, and the cells' phi.
void FluidForces::computeShares() {
  const Particles& p = *particles_;
  const Grid1D& grid = fluid_->grid;
  share_start_.assign(p.size() + 1, 0);
  shares_.clear();
  std::fill(exchange_->solid_fraction.begin(), exchange_->solid_fraction.end(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t first = shares_.size();
    double wet = 0.0;
    forEachCellOfSphere(grid, p.position(2, static_cast<Eigen::Index>(i)), p.radius[i], [&](std::size_t k, double volume) {
      shares_.push_back({static_cast<std::uint32_t>(k), volume});
      exchange_->solid_fraction[k] += volume / (exchange_->area * grid.height(k));
      wet += volume;
    });
    for (std::size_t s = first; s < shares_.size(); ++s) shares_[s].weight /= wet;
    share_start_[i + 1] = shares_.size();
  }
}

void FluidForces::execute(RunContext& context) {
  const double dt = context.nodeTimeStep();
  Particles& p = *particles_;
  // The fluid may build its grid in its own initialize (from a bed scene), after this one.
  if (exchange_->solid_fraction.size() != fluid_->grid.cells()) exchange_->resize(fluid_->grid.cells());
  computeShares();
  const std::size_t n = p.size();
  speed_.resize(n), diameter_.resize(n), phi_.resize(n), beta_.resize(n);
  fluid_velocity_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double phi = 0.0;
    for (std::size_t s = share_start_[i]; s < share_start_[i + 1]; ++s) {
      fluid_velocity_[i] += shares_[s].weight * fluid_->velocity[shares_[s].cell];
      phi += shares_[s].weight * exchange_->solid_fraction[shares_[s].cell];
    }
    const auto c = static_cast<Eigen::Index>(i);
    speed_[i] = (Eigen::Vector3d(fluid_velocity_[i], 0.0, 0.0) - p.velocity.col(c)).norm();
    diameter_[i] = 2.0 * p.radius[i];
    phi_[i] = std::min(imposed_hindrance_ ? imposed_solid_fraction_ : phi, 0.74);
  }
  drag_->dragFactors(speed_, diameter_, phi_, {fluid_->density, fluid_->kinematic_viscosity}, beta_);

  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    const double beta = isWet(i) ? beta_[i] : 0.0;
    const Eigen::Vector3d drag = beta * (Eigen::Vector3d(fluid_velocity_[i], 0.0, 0.0) - p.velocity.col(c));
    p.fluid_drag.col(c) = drag;
    for (std::size_t s = share_start_[i]; s < share_start_[i + 1]; ++s) {
      exchange_->momentum[shares_[s].cell] += shares_[s].weight * drag.x() * dt;
      exchange_->drag_coefficient[shares_[s].cell] += shares_[s].weight * beta * dt;
    }
  }
  deliverCorrection(dt);
  // The one place the force is written; the ledger counts its drag part.
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    const double wet_volume = isWet(i) ? p.classes[static_cast<std::size_t>(p.class_index[i])].volume() : 0.0;
    p.external_force.col(c) = p.fluid_drag.col(c) + wet_volume * buoyancy_per_volume_;
    exchange_->given_total += p.fluid_drag(0, c) * dt;
  }
  exchange_->elapsed += dt;
}

// Hands the fluid's correction of each cell to its grains, in proportion to w_pk beta_p.
void FluidForces::deliverCorrection(double dt) {
  const auto& owed = exchange_->correction;
  if (std::all_of(owed.begin(), owed.end(), [](double value) { return value == 0.0; })) return;  // between solves
  std::vector<double> weight_sum(exchange_->correction.size(), 0.0);
  for (std::size_t i = 0; i < particles_->size(); ++i)
    for (std::size_t s = share_start_[i]; s < share_start_[i + 1]; ++s)
      weight_sum[shares_[s].cell] += shares_[s].weight * beta_[i];
  for (std::size_t i = 0; i < particles_->size(); ++i) {
    double impulse = 0.0;
    for (std::size_t s = share_start_[i]; s < share_start_[i + 1]; ++s) {
      const std::size_t k = shares_[s].cell;
      if (weight_sum[k] > 0.0) impulse += exchange_->correction[k] * shares_[s].weight * beta_[i] / weight_sum[k];
    }
    particles_->fluid_drag(0, static_cast<Eigen::Index>(i)) += impulse / dt;
  }
  for (std::size_t k = 0; k < weight_sum.size(); ++k)
    if (weight_sum[k] > 0.0) exchange_->correction[k] = 0.0;  // delivered; kept where no grain can take it
}

void registerStageFluidForces(Registrar& registrar) { registerType<FluidForces>(registrar); }

}  // namespace bedload::plugins
