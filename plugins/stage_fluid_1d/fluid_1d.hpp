// fluid_1d (stage): the volume-averaged streamwise momentum balance of the
// fluid on a vertical grid from the no-slip bottom z_b to the free surface h
// (Chassagne et al. 2020, eq. 3; Maurin et al. 2015):
//
//     rho (1 - phi) du/dt = d/dz[ rho (1 - phi) (nu + nu_t) du/dz ] + rho (1 - phi) g sin(a) - n<f_x>
//
// Coupled (optional input `exchange` from fluid_forces): phi is the grains'
// solid fraction per cell, and the drag sink over a coupling period T is
//     n<f_x> = G_k / (V_k T) + beta_k (u_k - u_k^seen),  beta_k = B_k / (V_k T),
// with G_k the momentum the grains received in cell k during the period
// (from the profile u^seen they saw) and B_k the integral of their drag
// coefficients: the exact exchange plus an implicit linearised drag that
// keeps long periods stable in the dense bed. What the implicit part removes
// beyond G_k goes back to the exchange as a correction the grains receive at
// the next DEM step, so both sides exchange the same momentum (the ledger).
//
// with nu_t = l_m^2 |du/dz| from the `turbulence` model, u = 0 at z_b and
// zero stress at h. Finite volumes (u at cell centres, fluxes at faces; the
// bottom flux uses the half cell to the wall), backward Euler in time with
// the nonlinear turbulent flux solved to convergence each step (Newton, one
// tridiagonal solve per iteration), so steps far above the explicit limit
// dz^2 / nu_t are stable. Each call solves the fluid over the simulated time
// it covers, in steps of at most `fluid_time_step` (1e-5 s by default): the
// coupling period is the schedule's, `{every: 1.0e-2 s, run: [fluid]}` for
// the paper's 1e-2 s.
//
// Start: with `held_bed_spinup` T > 0, the first solve first advances the
// fluid alone for T over the grains held as they are (the drag coefficients
// and momentum of the first period), as YADE's HydroForceEngine scripts do
// with 1 s, so that the grains first feel a developed flow; the momentum the
// held grains take goes to the ground, and no simulated time passes.
//
// Domain: [bottom, free_surface], or with the `scene` input of a bedload bed
// [fixed bottom, h_w] (h_w from the Shields number), built once the bed is settled.
// Grid: `n_cells` cells, uniform or stretched geometrically with the top cell
// `stretching` times the bottom one (fine near the bed).
// Outputs: `fluid` (the profile), `series` (t, surface velocity, bed shear
// stress, iterations of the last step); time averages from `average_start` written to
// `group`: z, u_fluid, nu_t, mixing_length, reynolds_stress, fluid_shear_stress (viscous +
// turbulent; faces averaged to the centres) and phi_fluid (the phi it saw).
// Summary: bed_shear_stress, driving_stress rho g sin(a) int (1 - phi) dz, surface_velocity;
// coupled: drag_momentum_to_grains, drag_momentum_from_fluid and the largest
// relative imbalance of the ledger over the coupling steps; with a scene, theta_reynolds
// = max_z <R_xz> / ((rho_p - rho_f) g cos(a) d_l) (YADE's Shields number, a diagnostic).
#pragma once

#include <memory>

#include "bedload/core/registry.hpp"
#include "bedload/beds/bed_scene.hpp"
#include "bedload/data/drag_exchange.hpp"
#include "bedload/data/fluid_profile.hpp"
#include "bedload/data/profiles.hpp"
#include "bedload/data/time_series.hpp"
#include "bedload/interfaces/turbulence_model.hpp"

namespace bedload::plugins {

class Fluid1D : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "fluid_1d";
  static ParamDecl validParams();
  static Ports ports();
  explicit Fluid1D(const ParamSet& params);

  void connected() override;
  void initialize(RunContext& context) override;
  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;
  TimeStepLimit timeStepLimit() const override;
  PlannedSize plannedSize() const override { return {0.0, static_cast<double>(cells_)}; }

  const FluidProfile& profile() const { return *profile_; }
  // Advances by dt (one backward-Euler step); returns the iterations used.
  int advance(double dt);
  // rho (1 - phi) (nu + nu_t) du/dz at the bottom face (Pa).
  double bedShearStress() const;

 private:
  void buildGrid(double bottom, double free_surface);
  double reynoldsShields(const std::vector<double>& reynolds_stress) const;
  void prepareSolidFractionTerms();
  void updateTurbulence(const std::vector<double>& velocity);
  std::pair<double, double> stepResidual(double dt);
  void beginCouplingPeriod();
  void endFluidStep(double dt);
  void endCouplingPeriod();
  void advanceOver(double span, bool grains_feel_it);
  void spinUpOverHeldBed();
  template <class Self, class Visit>
  static void visitStateVectors(Self& self, Visit&& visit);

  std::shared_ptr<TurbulenceModel> turbulence_;
  std::shared_ptr<FluidProfile> profile_;
  std::shared_ptr<TimeSeries> series_;
  DragExchange* exchange_ = nullptr;
  const BedScene* scene_ = nullptr;
  std::vector<double> drag_rate_, drag_source_, seen_velocity_;  // per unit area: beta, beta u^seen - G / (A T)
  std::vector<double> period_correction_;  // correction added per cell in this coupling period (N s)
  double ledger_to_grains_ = 0.0;   // momentum given and owed to the grains at the last coupling step
  double largest_imbalance_ = 0.0;  // largest |removed - given - owed| / removed over the coupling steps
  double driving_acceleration_;  // g sin(a)
  double fluid_time_step_, tolerance_, average_start_;
  int max_iterations_;
  std::string group_;
  std::size_t cells_;
  double stretching_, initial_velocity_, held_bed_spinup_;
  bool spun_up_ = false;  // the first solve (and its held-bed spin-up) is done
  bool domain_given_;  // bottom and free_surface set (else from the scene)
  std::vector<double> shear_rate_;  // du/dz at the faces
  std::vector<double> face_solid_fraction_;
  std::vector<double> mixing_length_;  // at the faces, from the cells' solid fraction (prepareSolidFractionTerms)
  std::vector<double> cell_mass_;       // rho (1 - phi) h per cell (prepareSolidFractionTerms)
  bool solid_fraction_terms_ready_ = false;    // the three above follow the present solid fraction
  std::vector<double> inverse_face_spacing_;  // 1 / the distance between the centres beside each face (the wall for 0)
  std::vector<double> conductance_, offset_, diagonal_, iterate_, solution_, flux_;  // one step's scratch (advance)
  ProfileAverage average_;  // of velocity, solid fraction, eddy viscosity, Reynolds and total shear stress, l_m
  int last_iterations_ = 0;
};

void registerStageFluid1D(Registrar& registrar);

}  // namespace bedload::plugins
