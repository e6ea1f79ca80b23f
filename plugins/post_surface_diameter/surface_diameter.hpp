// surface_diameter (post_processor): the mean grain diameter of the bed surface
// (Chassagne et al. 2020, sec. III), from the time-averaged per-class solid
// fractions of `volume_slices` above z = 0 (the top of the bed at rest):
//     d_surf    = integral_0^inf (phi_s d_s + phi_l d_l) dz / integral_0^inf (phi_s + phi_l) dz,
//     dbar_surf = (d_surf - d_s) / (d_l - d_s)   in [0, 1] (1: only large grains at the surface).
// Columns phi_<small_class> and phi_<large_class>; samples from `average_start` on.
#pragma once

#include <memory>

#include "bedload/core/registry.hpp"
#include "bedload/data/profiles.hpp"

namespace bedload::plugins {

class SurfaceDiameter : public Node {
 public:
  static constexpr Kind kind = Kind::PostProcessor;
  static constexpr const char* type_name = "surface_diameter";
  static ParamDecl validParams();
  static Ports ports();
  explicit SurfaceDiameter(const ParamSet& params);

  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;

  // d_surf from the integrals of phi_s and phi_l above z = 0.
  double surfaceDiameter() const;

 private:
  double d_small_, d_large_, average_start_;
  std::string small_column_, large_column_;
  double small_integral_ = 0.0, large_integral_ = 0.0;  // summed over the samples
};

void registerSurfaceDiameter(Registrar& registrar);

}  // namespace bedload::plugins
