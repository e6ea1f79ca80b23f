// granular_bed (stage): a bed of one or two sphere classes over a rough fixed
// bottom, in a periodic box, placed as a loose lattice for the DEM to rain
// and pack under gravity.
//
//  - bottom: one fixed sphere of diameter d per d x d cell, centres at random
//    heights within one diameter; d is that of the grains resting on it (d_small,
//    or d_large without small grains) unless `bottom_diameter` is given;
//  - above it N_s layers of small and then N_l layers of large spheres, with
//    count_i = phi_max L_x L_y N_i d_i / (pi d_i^3 / 6) (the paper's layer rule),
//    on a lattice of pitch `lattice_spacing` d_i with random offsets.
//
// Scene facts stated for the contact law (before the run): the classes and
//     P_max = (rho_p - rho_f) phi_max |g| cos(a) H,   H = N_s d_s + N_l d_l,
// the largest static granular pressure (rho_f = 0 for a dry bed).
// The spheres are placed when the run initialises; `execute` has nothing to do.
#pragma once

#include <memory>

#include "bedload/core/registry.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/beds/packing.hpp"

namespace bedload::plugins {

class GranularBed : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "granular_bed";
  static ParamDecl validParams();
  static Ports ports();
  explicit GranularBed(const ParamSet& params);

  void initialize(RunContext& context) override;
  PlannedSize plannedSize() const override { return {bed_.plannedSpheres(particles_->box), 0.0}; }
  void execute(RunContext&) override {}

 private:
  std::shared_ptr<Particles> particles_;
  BedLayers bed_;
  BedClasses classes_;
};

void registerGranularBed(Registrar& registrar);

}  // namespace bedload::plugins
