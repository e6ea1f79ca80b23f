// fluid_forces (stage): the fluid's forces on every sphere, each DEM step
// (Chassagne et al. 2020, eqs. 1-2), written into the particles' external force:
//
//   drag      f_D = beta_p (u_p e_x - v_p),  beta_p from the `drag` closure with
//             |u_p e_x - v_p|, d_p and the local solid fraction phi_p;
//   buoyancy  bed_normal: rho_f V_p |g| cos(a) e_z (hydrostatic pressure in the
//             tilted frame; the streamwise weight is not reduced), or
//             full: -rho_f V_p g.
//
// u_p and phi_p (`sampling: sphere_average`) are the fluid velocity and solid
// fraction averaged over the sphere, each fluid cell k weighted by the share
// w_pk of the sphere's volume inside it (exact caps), normalised over the part
// inside the fluid domain (a sphere wholly above the free surface feels no
// fluid); the sums over a sphere's cells are done in O(1) per sphere
// (bedload/dem/column_integrals.hpp). The same weights put the drag back into
// the cells: the exchange accumulates the momentum given to the grains and the
// integral of w_pk beta_p for the fluid's implicit drag, and the correction the
// fluid leaves after a solve is handed to the grains of each cell at the next
// step in proportion to w_pk beta_p. `sampling: centre_cell` takes instead the
// values of the cell holding the sphere's centre, as YADE's HydroForceEngine
// does (Maurin et al. 2015), and puts the sphere's whole drag back into that
// cell (w_pk = 1 there), so the fluid's implicit drag is the linearisation of
// the drag the grains feel. (Spreading it over the sphere's cells while
// sampling one cell left the other cells' fluid with no restoring drag, and
// the fluid in a bed with no eddy viscosity diverged.) Fixed spheres exert
// drag on the fluid like the others (they do not move): the fluid seeping
// through the rough bottom needs it, and YADE's engine counts them too.
// `sphere_slices: mirrored_in_cell` reproduces YADE 2023.02a's solid fraction:
// its averageProfile puts into each cell the slice of the sphere mirrored
// about the centre of the cell holding its centre (a sphere at z in cell k
// counts as one at 2 z_k - z), a jitter of up to one cell per sphere.
//
// `resample_period` (s; 0: every step) sets how often each sphere is sampled
// afresh: its place on the grid, u_p, phi_p, beta_p (and its eddy). In between,
// every step drags it by f_D = beta_p (u_p e_x + u' - v_p) with the sampled
// beta_p, u_p, u' and that step's v_p, and its streamwise momentum f_x dt is
// summed per sphere; at the end of the period the sums, and beta_p times the
// period, go to the cells of its sampled place. The exchange is the same as
// depositing at every step from the sampled place; momentum the grains received
// in a period that is not over when the fluid solves is held back
// (DragExchange::held_back) and reaches the fluid at its next solve. The
// particle relaxation time m / beta_p (~0.1 s for 6 mm grains at 0.5 m/s) is
// hundreds of periods of 3e-4 s, so the sample follows each grain closely.
// The step's forces are one vectorised pass over the spheres (drag, what each
// holds for the fluid, buoyancy, the ledger's sums), each thread on a block.
//
// `fluctuation` (optional, a velocity_fluctuation closure) adds a turbulent
// velocity u' to what each mobile grain sees: f_D = beta_p (u_p e_x + u' - v_p),
// beta_p from |u_p e_x + u' - v_p|. Each grain keeps its eddy until it expires
// (checked at each sample); the eddies are checkpointed with their draw counts.
// Only the streamwise drag goes back to the 1-D fluid.
#pragma once

#include <memory>
#include <optional>

#include "bedload/core/registry.hpp"
#include "bedload/data/drag_exchange.hpp"
#include "bedload/data/fluid_profile.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/dem/column_integrals.hpp"
#include "bedload/interfaces/drag_closure.hpp"
#include "bedload/interfaces/velocity_fluctuation.hpp"

namespace bedload::plugins {

class FluidForces : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "fluid_forces";
  static ParamDecl validParams();
  static Ports ports();
  explicit FluidForces(const ParamSet& params);

  void initialize(RunContext& context) override;
  void execute(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;

 private:
  void prepareColumn();
  void sampleAfresh(const RunContext& context);
  void handOverToFluid();
  std::int64_t stepsPerSample(double dt) const;
  void renewEddies(const RunContext& context);
  // The fluid velocity sphere i sees: its mean u_p e_x and its eddy's u'.
  Eigen::Vector3d seenFluidVelocity(std::size_t i) const;
  void placeSpheres();
  void sampleFluid();
  void keepSampledForces();
  // What a block of spheres adds to the ledger in a step, on its own cache line.
  struct alignas(64) LedgerPart {
    double given = 0.0;  // x-momentum given to the grains (with the fluid's correction)
    double held = 0.0;   // x-momentum the spheres hold for the fluid
  };
  void applyForces(double dt, bool owed);
  template <bool Owed>
  LedgerPart forcesOnBlock(double dt, std::size_t begin, std::size_t end);
  void depositHeldMomentum();
  template <class Body>
  void forEachInBlocks(Body&& body);
  template <class Weight>
  void depositInBlocks(Weight&& weight, std::vector<double>& out);
  template <class Weight>
  void depositShares(Weight&& weight, std::vector<double>& out);
  void followReorder(const ParticleOrder& order);
  std::size_t centreCell(std::size_t i) const;
  ColumnIntegrals::Placement placeSphere(std::size_t i) const;
  double seenBy(const ColumnIntegrals::Moments& profile, std::size_t i) const;
  bool deliverCorrection(double dt);
  // A sphere with some volume inside the fluid domain.
  bool isWet(std::size_t i) const { return placement_[i].volume > 0.0; }

  std::shared_ptr<DragClosure> drag_;
  std::shared_ptr<VelocityFluctuation> fluctuation_;  // null: none
  std::shared_ptr<DragExchange> exchange_;
  Particles* particles_ = nullptr;
  const FluidProfile* fluid_ = nullptr;
  bool full_buoyancy_, imposed_hindrance_, centre_sampling_, mirrored_slices_;
  double imposed_solid_fraction_, gravity_, slope_, resample_period_;
  std::optional<ColumnIntegrals> column_;  // of the fluid's grid
  std::vector<ColumnIntegrals::Placement> placement_;  // of each sphere, at its last sample
  std::vector<double> sampled_height_;                  // z of each sphere at its last sample
  Eigen::Vector3d buoyancy_per_volume_ = Eigen::Vector3d::Zero();
  std::vector<double> speed_, diameter_, phi_, fluid_velocity_;
  std::vector<double> beta_;  // of each sphere at its sample; 0 for a dry one
  // The sample in progress: its steps and time so far, each sphere's x-momentum f_x dt summed over it.
  std::int64_t sample_steps_ = 0;
  double sample_time_ = 0.0;
  std::vector<double> held_momentum_;
  // Kept from step to step so that a step allocates nothing: the profiles' prefix
  // moments, a pair of deposits per thread.
  ColumnIntegrals::Moments velocity_moments_, solid_fraction_moments_;
  std::vector<ColumnIntegrals::Deposit> first_deposits_, second_deposits_;
  // Kept from the sample for its steps: V_p (0 when dry), u_p e_x + u'.
  std::vector<double> wet_volume_;
  Eigen::Matrix3Xd seen_velocity_;
  std::vector<double> owed_drag_;  // the fluid's correction handed to each sphere at this step
  std::vector<LedgerPart> ledger_parts_;  // one per thread
  // Each grain's eddy: u' (3 x N), when it expires, how many it has drawn.
  Eigen::Matrix3Xd eddy_velocity_;
  std::vector<double> eddy_expiry_;
  std::vector<std::int64_t> eddy_draws_;
};

void registerStageFluidForces(Registrar& registrar);

}  // namespace bedload::plugins
