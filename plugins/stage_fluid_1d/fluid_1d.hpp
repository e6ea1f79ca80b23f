// fluid_1d (stage): the volume-averaged streamwise momentum balance of the
// fluid on a vertical grid from the no-slip bottom z_b to the free surface h
// (Chassagne et al. 2020, eq. 3; Maurin et al. 2015):
//
//     rho (1 - phi) du/dt = d/dz[ rho (1 - phi) (nu + nu_t) du/dz ] + rho (1 - phi) g sin(a)
//
// with nu_t = l_m^2 |du/dz| from the `turbulence` model, u = 0 at z_b and
// zero stress at h. Finite volumes (u at cell centres, fluxes at faces; the
// bottom flux uses the half cell to the wall), backward Euler in time with
// the nonlinear turbulent flux solved to convergence each step (Newton, one
// tridiagonal solve per iteration), so steps far above the explicit limit
// dz^2 / nu_t are stable. Each call advances the fluid
// over the time it covers (its `every: N` coupling period) in steps of at
// most `fluid_time_step`.
//
// Grid: `n_cells` cells, uniform or stretched geometrically with the top cell
// `stretching` times the bottom one (fine near the bed).
// Outputs: `fluid` (the profile), `series` (t, surface velocity, bed shear
// stress, iterations of the last step); time averages from `average_start` written to
// `group`: z, u_fluid, nu_t, reynolds_stress (faces averaged to the centres).
// Summary: bed_shear_stress, driving_stress rho g sin(a) int (1 - phi) dz, surface_velocity.
#pragma once

#include <memory>

#include "bedload/core/registry.hpp"
#include "bedload/data/fluid_profile.hpp"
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

  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  TimeStepLimit timeStepLimit() const override;

  const FluidProfile& profile() const { return *profile_; }
  // Advances by dt (one backward-Euler step); returns the iterations used.
  int advance(double dt);
  // rho (1 - phi) (nu + nu_t) du/dz at the bottom face (Pa).
  double bedShearStress() const;

 private:
  void updateTurbulence(const std::vector<double>& velocity);
  void accumulateAverage();

  std::shared_ptr<TurbulenceModel> turbulence_;
  std::shared_ptr<FluidProfile> profile_;
  std::shared_ptr<TimeSeries> series_;
  double driving_acceleration_;  // g sin(a)
  double fluid_time_step_, tolerance_, average_start_;
  int max_iterations_;
  std::string group_;
  std::vector<double> shear_rate_;  // du/dz at the faces
  std::vector<double> face_solid_fraction_;
  std::vector<double> sum_velocity_, sum_eddy_viscosity_, sum_reynolds_stress_;
  std::size_t samples_ = 0;
  int last_iterations_ = 0;
};

void registerStageFluid1D(Registrar& registrar);

}  // namespace bedload::plugins
