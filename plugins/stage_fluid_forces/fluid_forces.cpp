#include "fluid_forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

#include "bedload/core/thread_blocks.hpp"
#include "bedload/dem/engine.hpp"
#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

ParamDecl FluidForces::validParams() {
  ParamDecl decl("Drag and buoyancy of the 1-D fluid on every sphere, and the momentum exchange back to the fluid");
  decl.addReference("drag", Kind::DragClosure, "drag closure");
  decl.addReference("fluctuation", Kind::VelocityFluctuation,
                    "turbulent velocity fluctuation the grains see (a velocity_fluctuation closure); none if left out")
      .optional();
  decl.addChoice("buoyancy", {"bed_normal", "full"},
                 "bed_normal: rho_f V |g| cos(a) e_z (the paper's); full: -rho_f V g")
      .defaultValue(std::string("bed_normal"));
  decl.addChoice("hindrance", {"local", "imposed"}, "solid fraction seen by the drag: local, or imposed_solid_fraction")
      .defaultValue(std::string("local"));
  decl.addDouble("imposed_solid_fraction", "phi for `hindrance: imposed`").unit("1").defaultValue(0.0).atLeast(0.0)
      .lessThan(0.74);
  decl.addChoice("sampling", {"sphere_average", "centre_cell"},
                 "fluid velocity and solid fraction seen by a sphere: averaged over its volume, or those of the cell "
                 "holding its centre (YADE's)")
      .defaultValue(std::string("sphere_average"));
  decl.addChoice("sphere_slices", {"exact", "mirrored_in_cell"},
                 "the share of a sphere's volume in each cell (solid fraction, sphere averages): exact, or mirrored "
                 "about the centre of the cell holding its centre, as YADE 2023.02a's averageProfile")
      .defaultValue(std::string("exact"));
  decl.addDouble("resample_period",
                 "simulated time between fresh samples of each sphere (its place on the grid, u_p, phi_p, beta_p, its "
                 "eddy); in between, each step drags it by beta_p (u_p e_x + u' - v_p) with that step's v_p; 0: every step")
      .unit("s").defaultValue(0.0).atLeast(0.0);
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).atLeast(0.0)
      .sceneConstant("gravity");
  decl.addDouble("slope", "tan(a) of the bed").unit("1").defaultValue(0.1).atLeast(0.0)
      .sceneConstant("slope");
  return decl;
}

Ports FluidForces::ports() {
  return Ports()
      .input<Particles>("particles", "the spheres: the fluid forces are added to their external force",
                        PortAccess::Accumulate)
      .input<FluidProfile>("fluid", "the fluid velocity and grid (a lagged edge from the fluid)")
      .output<DragExchange>("exchange", "momentum given to the grains per fluid cell, for the fluid");
}

FluidForces::FluidForces(const ParamSet& params)
    : drag_(params.reference<DragClosure>("drag")),
      fluctuation_(params.has("fluctuation") ? params.reference<VelocityFluctuation>("fluctuation") : nullptr),
      full_buoyancy_(params.getString("buoyancy") == "full"),
      imposed_hindrance_(params.getString("hindrance") == "imposed"),
      centre_sampling_(params.getString("sampling") == "centre_cell"),
      mirrored_slices_(params.getString("sphere_slices") == "mirrored_in_cell"),
      imposed_solid_fraction_(params.getDouble("imposed_solid_fraction")),
      gravity_(params.getDouble("gravity")),
      slope_(params.getDouble("slope")),
      resample_period_(params.getDouble("resample_period")) {
  exchange_ = provide<DragExchange>("exchange");
  if (fluctuation_ && !fluctuation_->fluctuates()) fluctuation_.reset();  // `none`: nothing to draw or keep
}

void FluidForces::initialize(RunContext&) {
  particles_ = &writableInput<Particles>("particles");
  fluid_ = &input<FluidProfile>("fluid");
  particles_->reorder_listeners.add([this](const ParticleOrder& order) { followReorder(order); });
  exchange_->area = particles_->box.area();
  const Eigen::Vector3d gravity = slopeGravity(gravity_, slope_);
  buoyancy_per_volume_ = full_buoyancy_ ? Eigen::Vector3d(-fluid_->density * gravity)
                                        : Eigen::Vector3d(0.0, 0.0, -fluid_->density * gravity.z());
}

// The DEM reordered the spheres: every per-sphere array in the new order (those
// not sized yet stay empty), so that a sample in progress carries on unchanged.
void FluidForces::followReorder(const ParticleOrder& order) {
  const auto follow = [&](auto& values) { followOrder(values, order); };
  follow(placement_), follow(sampled_height_), follow(speed_), follow(diameter_), follow(phi_);
  follow(fluid_velocity_), follow(beta_), follow(held_momentum_), follow(wet_volume_), follow(seen_velocity_);
  follow(owed_drag_), follow(eddy_velocity_), follow(eddy_expiry_), follow(eddy_draws_);
}

// Each sphere's place on the fluid grid (its volume inside the domain), and the cells' solid fraction.
void FluidForces::placeSpheres() {
  const Particles& p = *particles_;
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  sampled_height_.resize(p.size());
  placement_.resize(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    sampled_height_[i] = p.position(2, i);
    placement_[i] = placeSphere(i);
  }
  std::vector<double>& phi = exchange_->solid_fraction;
  std::fill(phi.begin(), phi.end(), 0.0);
  depositInBlocks([](std::size_t) { return 1.0; }, phi);
  for (std::size_t k = 0; k < phi.size(); ++k) phi[k] /= exchange_->area * fluid_->grid.height(k);
}

// out_k += sum_p weight(p) V_pk over the wet spheres, split between the threads
// in blocks of particles whose sums are added in block order (the same values
// for a given thread count).
template <class Weight>
void FluidForces::depositInBlocks(Weight&& weight, std::vector<double>& out) {
  forEachInBlocks([&](std::size_t i, ColumnIntegrals::Deposit& part, ColumnIntegrals::Deposit&) {
    if (isWet(i)) part.add(placement_[i], weight(i));
  });
  for (auto& part : first_deposits_) part.finish(out);
}

// body(i, first, second) for every sphere, each thread over its contiguous block
// of spheres with its own pair of deposits (kept from step to step, on the current column).
template <class Body>
void FluidForces::forEachInBlocks(Body&& body) {
  const auto blocks = static_cast<std::size_t>(omp_get_max_threads());
  if (first_deposits_.size() != blocks) {
    first_deposits_.clear(), second_deposits_.clear();
    for (std::size_t b = 0; b < blocks; ++b) first_deposits_.emplace_back(*column_), second_deposits_.emplace_back(*column_);
  }
#pragma omp parallel num_threads(static_cast<int>(blocks))
  {
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const ItemRange share = threadShare(placement_.size());
    for (std::size_t i = share.begin; i < share.end; ++i) body(i, first_deposits_[thread], second_deposits_[thread]);
  }
}

// Deposits each wet sphere's weight(p) into the cells it samples: sum_p weight(p) w_pk,
// w_pk = V_pk / V_p, or (centre_cell) all of it into the cell of its centre, in particle order.
template <class Weight>
void FluidForces::depositShares(Weight&& weight, std::vector<double>& out) {
  if (!centre_sampling_) {
    depositInBlocks([&](std::size_t i) { return weight(i) / placement_[i].volume; }, out);
    return;
  }
  for (std::size_t i = 0; i < placement_.size(); ++i)
    if (isWet(i)) out[centreCell(i)] += weight(i);
}

std::size_t FluidForces::centreCell(std::size_t i) const { return column_->cellAt(sampled_height_[i]); }

// Sphere i's slices on the grid, from its sampled height; `mirrored_in_cell`: the slices of a sphere
// whose centre is mirrored about the centre of its cell, z -> 2 z_k - z (YADE 2023.02a's averageProfile
// takes the cell bounds relative to the centre with the wrong sign), in the same cell. A centre
// outside the domain is not mirrored.
ColumnIntegrals::Placement FluidForces::placeSphere(std::size_t i) const {
  const double z = sampled_height_[i];
  const auto& faces = fluid_->grid.faces();
  if (!mirrored_slices_ || z < faces.front() || z >= faces.back()) return column_->place(z, particles_->radius[i]);
  const std::size_t cell = centreCell(i);
  return column_->place(faces[cell] + faces[cell + 1] - z, particles_->radius[i]);
}

// What wet sphere i sees of a per-cell profile q: sum_k q_k w_pk, or (centre_cell) q of its centre's cell.
double FluidForces::seenBy(const ColumnIntegrals::Moments& profile, std::size_t i) const {
  if (centre_sampling_) return profile.value[centreCell(i)];
  return column_->integrate(profile, placement_[i]) / placement_[i].volume;
}

void FluidForces::execute(RunContext& context) {
  const double dt = context.nodeTimeStep();
  prepareColumn();
  if (sample_steps_ == 0) sampleAfresh(context);
  const bool owed = deliverCorrection(dt);
  applyForces(dt, owed);
  exchange_->elapsed += dt;
  sample_time_ += dt;
  if (++sample_steps_ >= stepsPerSample(dt)) handOverToFluid();
}

// The fluid may build its grid in its own initialize (from a bed scene), after this one;
// a restored sample places its spheres again at their sampled heights.
void FluidForces::prepareColumn() {
  if (exchange_->solid_fraction.size() != fluid_->grid.cells()) exchange_->resize(fluid_->grid.cells());
  if (!column_ || column_->cells() != fluid_->grid.cells()) {
    column_.emplace(fluid_->grid);
    first_deposits_.clear(), second_deposits_.clear();
  }
  if (sample_steps_ > 0 && placement_.size() != sampled_height_.size()) {
    placement_.resize(sampled_height_.size());
    for (std::size_t i = 0; i < placement_.size(); ++i) placement_[i] = placeSphere(i);
    keepSampledForces();
  }
}

// Each sphere's place, eddy, fluid velocity, solid fraction and drag factor at this step.
void FluidForces::sampleAfresh(const RunContext& context) {
  placeSpheres();
  if (fluctuation_) renewEddies(context);
  sampleFluid();
  drag_->dragFactors(speed_, diameter_, phi_, {fluid_->density, fluid_->kinematic_viscosity}, beta_);
  for (std::size_t i = 0; i < beta_.size(); ++i)
    if (!isWet(i)) beta_[i] = 0.0;  // no fluid, no drag
  keepSampledForces();
  held_momentum_.assign(particles_->size(), 0.0);
}

// What every step of the sample reuses: the volume of the wet spheres (0 for the
// dry ones) and the fluid velocity each sees.
void FluidForces::keepSampledForces() {
  const Particles& p = *particles_;
  const std::size_t n = p.size();
  wet_volume_.resize(n);
  seen_velocity_.resize(3, static_cast<Eigen::Index>(n));
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    wet_volume_[i] = isWet(i) ? p.classes[static_cast<std::size_t>(p.class_index[i])].volume() : 0.0;
    seen_velocity_.col(static_cast<Eigen::Index>(i)) = seenFluidVelocity(i);
  }
}

std::int64_t FluidForces::stepsPerSample(double dt) const {
  return std::max<std::int64_t>(1, std::llround(resample_period_ / dt));
}

// The end of a sample: its momentum and drag coefficient go to the cells of each sphere's sampled place.
void FluidForces::handOverToFluid() {
  depositHeldMomentum();
  exchange_->held_back = 0.0;
  sample_steps_ = 0;
  sample_time_ = 0.0;
}

// What each sphere sees of the fluid: its velocity u_p, the relative speed |u_p e_x + u' - v_p| and phi_p.
void FluidForces::sampleFluid() {
  const Particles& p = *particles_;
  column_->moments(fluid_->velocity, velocity_moments_);
  column_->moments(exchange_->solid_fraction, solid_fraction_moments_);
  const std::size_t n = p.size();
  speed_.resize(n), diameter_.resize(n), phi_.resize(n), beta_.resize(n);
  fluid_velocity_.assign(n, 0.0);
  // Each particle on its own below (no sums across particles): any thread count gives the same values.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double phi = 0.0;
    if (isWet(i)) {
      fluid_velocity_[i] = seenBy(velocity_moments_, i);
      phi = seenBy(solid_fraction_moments_, i);
    }
    speed_[i] = (seenFluidVelocity(i) - p.velocity.col(static_cast<Eigen::Index>(i))).norm();
    diameter_[i] = 2.0 * p.radius[i];
    phi_[i] = std::min(imposed_hindrance_ ? imposed_solid_fraction_ : phi, 0.74);
  }
}

// The one place the force is written: in one pass over the spheres (forcesOnBlock),
// each thread on its contiguous block, what the fluid does to each sphere at this
// step, and the ledger's sums, per block and added in block order.
void FluidForces::applyForces(double dt, bool owed) {
  const auto blocks = static_cast<std::size_t>(omp_get_max_threads());
  ledger_parts_.assign(blocks, LedgerPart{});
#pragma omp parallel num_threads(static_cast<int>(blocks))
  {
    const ItemRange share = threadShare(particles_->size());
    LedgerPart& part = ledger_parts_[static_cast<std::size_t>(omp_get_thread_num())];
    part = owed ? forcesOnBlock<true>(dt, share.begin, share.end) : forcesOnBlock<false>(dt, share.begin, share.end);
  }
  double given = exchange_->given_total, held = 0.0;
  for (const LedgerPart& part : ledger_parts_) given += part.given, held += part.held;
  exchange_->given_total = given;
  exchange_->held_back = held;
}

// Spheres [begin, end) at this step: the drag f_D = beta_p (u_p e_x + u' - v_p) from
// the sample and this step's v_p, f_D,x dt added to what the sphere holds for the
// fluid, then (`Owed`) the fluid's correction added to f_D,x; f_D kept in
// fluid_drag and f_D + V_p b (the buoyancy) added to the external force. Returns
// the block's x-momentum given to the grains in the step (with the correction)
// and the momentum its spheres hold. Plain arrays, no branch (the dry spheres
// have beta_p = V_p = 0): GCC 12 vectorises the loop for AVX-512 (-fopt-info-vec:
// "loop vectorized using 64 byte vectors", the x, y, z columns read as
// interleaved groups of three).
template <bool Owed>
FluidForces::LedgerPart FluidForces::forcesOnBlock(double dt, std::size_t begin, std::size_t end) {
  Particles& p = *particles_;
  const double* const beta = beta_.data();
  const double* const seen = seen_velocity_.data();
  const double* const velocity = p.velocity.data();
  const double* const volume = wet_volume_.data();
  const double* const owed = owed_drag_.data();
  double* const drag = p.fluid_drag.data();
  double* const force = p.external_force.data();
  double* const held = held_momentum_.data();
  const double bx = buoyancy_per_volume_.x(), by = buoyancy_per_volume_.y(), bz = buoyancy_per_volume_.z();
  double given = 0.0, held_sum = 0.0;
#pragma omp simd reduction(+ : given, held_sum)
  for (std::size_t i = begin; i < end; ++i) {
    double fx = beta[i] * (seen[3 * i] - velocity[3 * i]);
    const double fy = beta[i] * (seen[3 * i + 1] - velocity[3 * i + 1]);
    const double fz = beta[i] * (seen[3 * i + 2] - velocity[3 * i + 2]);
    held[i] += fx * dt;
    held_sum += held[i];
    if constexpr (Owed) fx += owed[i];
    drag[3 * i] = fx, drag[3 * i + 1] = fy, drag[3 * i + 2] = fz;
    force[3 * i] += fx + volume[i] * bx;
    force[3 * i + 1] += fy + volume[i] * by;
    force[3 * i + 2] += fz + volume[i] * bz;
    given += fx * dt;
  }
  return {given, held_sum};
}

// What the spheres exchanged over the sample, into the cells they sampled (w_pk shares): the
// momentum sum f_x dt and the drag coefficient beta_p times the sample's time, per block of
// particles in block order.
void FluidForces::depositHeldMomentum() {
  if (centre_sampling_) {
    depositShares([&](std::size_t i) { return held_momentum_[i]; }, exchange_->momentum);
    depositShares([&](std::size_t i) { return beta_[i] * sample_time_; }, exchange_->drag_coefficient);
    return;
  }
  forEachInBlocks([&](std::size_t i, ColumnIntegrals::Deposit& momentum, ColumnIntegrals::Deposit& coefficient) {
    if (!isWet(i)) return;
    const ColumnIntegrals::Placement& sphere = placement_[i];
    momentum.add(sphere, held_momentum_[i] / sphere.volume);
    coefficient.add(sphere, beta_[i] * sample_time_ / sphere.volume);
  });
  for (auto& part : first_deposits_) part.finish(exchange_->momentum);
  for (auto& part : second_deposits_) part.finish(exchange_->drag_coefficient);
}

// Hands the fluid's correction of each cell to the grains that sample it, in proportion to w_pk beta_p:
// the extra drag of each sphere at this step (owed_drag_); false when nothing is owed to grains.
bool FluidForces::deliverCorrection(double dt) {
  const auto& owed = exchange_->correction;
  // Between solves nothing is owed where grains are (phi_k > 0); what is kept in
  // cells no grain reaches stays there (it would be delivered to no one).
  const auto& phi = exchange_->solid_fraction;
  bool owed_to_grains = false;
  for (std::size_t k = 0; k < owed.size(); ++k) owed_to_grains = owed_to_grains || (owed[k] != 0.0 && phi[k] > 0.0);
  if (!owed_to_grains) return false;
  std::vector<double> weight_sum(owed.size(), 0.0), per_weight(owed.size(), 0.0);
  depositShares([&](std::size_t i) { return beta_[i]; }, weight_sum);
  for (std::size_t k = 0; k < owed.size(); ++k)
    if (weight_sum[k] > 0.0) per_weight[k] = owed[k] / weight_sum[k];
  const auto correction = column_->moments(per_weight);
  const auto n = static_cast<std::ptrdiff_t>(particles_->size());
  owed_drag_.resize(particles_->size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) owed_drag_[i] = isWet(i) ? beta_[i] * seenBy(correction, i) / dt : 0.0;
  for (std::size_t k = 0; k < weight_sum.size(); ++k)
    if (weight_sum[k] > 0.0) exchange_->correction[k] = 0.0;  // delivered; kept where no grain can take it
  return true;
}

Eigen::Vector3d FluidForces::seenFluidVelocity(std::size_t i) const {
  const Eigen::Vector3d mean(fluid_velocity_[i], 0.0, 0.0);
  return fluctuation_ ? Eigen::Vector3d(mean + eddy_velocity_.col(static_cast<Eigen::Index>(i))) : mean;
}

// A new eddy for each wet mobile grain whose eddy expired (its k-th from the seed, its id and k);
// no eddy for fixed or dry grains. Each grain on its own: any thread count gives the same values.
void FluidForces::renewEddies(const RunContext& context) {
  const Particles& p = *particles_;
  const auto n = static_cast<Eigen::Index>(p.size());
  if (eddy_velocity_.cols() != n) {
    eddy_velocity_ = Eigen::Matrix3Xd::Zero(3, n);
    eddy_expiry_.assign(p.size(), -std::numeric_limits<double>::infinity());
    eddy_draws_.assign(p.size(), 0);
  }
  const double now = context.time();
  const FluidProperties fluid{fluid_->density, fluid_->kinematic_viscosity};
  const auto& stress = fluid_->reynolds_stress;
  if (stress.size() != fluid_->grid.cells() + 1) return;  // before the fluid's first solve: no stress yet
#pragma omp parallel for schedule(static)
  for (Eigen::Index c = 0; c < n; ++c) {
    const auto i = static_cast<std::size_t>(c);
    if (now < eddy_expiry_[i] || p.fixed[i]) continue;  // a fixed grain's eddy stays zero
    const std::size_t cell = centreCell(i);
    const VelocityFluctuation::Site site{p.position(2, c), fluid_->grid.top(), 0.5 * (stress[cell] + stress[cell + 1])};
    if (!isWet(i) || !fluctuation_->inFlow(site)) {
      eddy_velocity_.col(c).setZero();  // looked at again at the next step
      continue;
    }
    const auto eddy = fluctuation_->draw(site, fluid, eddyNormals(context.seed(), p.id[i], eddy_draws_[i]++));
    eddy_velocity_.col(c) = eddy.velocity;
    eddy_expiry_[i] = now + eddy.lifetime;
  }
}

// A sample in progress (resample_period above a step) and the eddies.
void FluidForces::saveState(const StateWriter& out) const {
  if (sample_steps_ > 0) {
    out.put("sample_steps", sample_steps_);
    out.put("sample_time", sample_time_);
    out.put("sampled_height", sampled_height_);
    out.put("drag_factor", beta_);
    out.put("fluid_velocity", fluid_velocity_);
    out.put("held_momentum", held_momentum_);
  }
  if (!fluctuation_) return;
  out.put("eddy_velocity", eddy_velocity_);
  out.put("eddy_expiry", eddy_expiry_);
  out.put("eddy_draws", eddy_draws_);
}

void FluidForces::restoreState(const StateReader& in, RunContext&) {
  sample_steps_ = in.has("sample_steps") ? in.getInt("sample_steps") : 0;
  sample_time_ = 0.0;
  if (sample_steps_ > 0) {
    sample_time_ = in.getDouble("sample_time");
    in.get("sampled_height", sampled_height_);
    in.get("drag_factor", beta_);
    in.get("fluid_velocity", fluid_velocity_);
    in.get("held_momentum", held_momentum_);
    placement_.clear();  // placed again from the sampled heights once the grid is there
  }
  if (!fluctuation_) return;
  in.get("eddy_velocity", eddy_velocity_);
  in.get("eddy_expiry", eddy_expiry_);
  in.get("eddy_draws", eddy_draws_);
}

void registerStageFluidForces(Registrar& registrar) { registerType<FluidForces>(registrar); }

}  // namespace bedload::plugins
