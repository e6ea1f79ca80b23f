#include "granular_bed.hpp"

#include <spdlog/spdlog.h>

#include <random>
#include <string>

#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

void checkBed(const ParamSet& params, std::vector<ParamIssue>& issues) {
  if (params.getDouble("d_small") > params.getDouble("d_large"))
    issues.push_back({"d_small", "d_small must not exceed d_large (the large grains lie over the small ones)"});
  if (params.getDouble("n_small_layers") + params.getDouble("n_large_layers") <= 0.0)
    issues.push_back({"n_large_layers", "the bed needs at least some mobile grains (n_small_layers + n_large_layers > 0)"});
  const double range = 2.0 * (2.0 * params.getDouble("d_large"));
  for (const char* side : {"domain_length_x", "domain_length_y"})
    if (params.getDouble(side) <= range)
      issues.push_back({side, fmt::format("the periodic box must be longer than 4 d_large = {:.4g} m", range)});
}

}  // namespace

ParamDecl GranularBed::validParams() {
  ParamDecl decl("Bed of small and large spheres over a rough fixed bottom, placed loose for the DEM to rain");
  decl.addDouble("d_small", "diameter of the small grains").unit("m").defaultValue(3.0e-3)
      .greaterThan(0.0);
  decl.addDouble("d_large", "diameter of the large grains").unit("m").defaultValue(6.0e-3).greaterThan(0.0);
  decl.addDouble("bottom_diameter", "diameter of the rough bottom's fixed spheres; 0: that of the grains resting on "
                 "it (d_small, or d_large when the bed holds no small grain)")
      .unit("m").defaultValue(0.0).atLeast(0.0);
  decl.addDouble("n_small_layers", "N_s, layers of small grains").unit("1").defaultValue(4.5).atLeast(0.0);
  decl.addDouble("n_large_layers", "N_l, layers of large grains over them").unit("1").defaultValue(2.0).atLeast(0.0);
  decl.addDouble("domain_length_x", "periodic box length streamwise").unit("m").defaultValue(0.09).greaterThan(0.0);
  decl.addDouble("domain_length_y", "periodic box length spanwise").unit("m").defaultValue(0.09).greaterThan(0.0);
  decl.addDouble("density", "grain density rho_p").unit("kg/m^3").defaultValue(2500.0).greaterThan(0.0)
      .sceneConstant("grain_density");
  decl.addDouble("packing_fraction", "phi_max of the layer rule").unit("1").defaultValue(0.61)
      .greaterThan(0.0).lessThan(0.75);
  for (const char* constant : {"fluid_density", "gravity", "slope"})
    decl.retire(constant, "the bed states its grains and the contact law weighs them (the rigid-grain rule's P_max); "
                          "declare the scene's " + std::string(constant) + " in `physics:`");
  decl.addDouble("lattice_spacing", "pitch of the loose lattice, in diameters").unit("1").defaultValue(1.2)
      .greaterThan(1.0);
  decl.addCrossCheck(checkBed);
  return decl;
}

Ports GranularBed::ports() { return Ports().output<Particles>("particles", "the fixed bottom and the mobile grains"); }

GranularBed::GranularBed(const ParamSet& params) {
  bed_.d_small = params.getDouble("d_small");
  bed_.d_large = params.getDouble("d_large");
  bed_.n_small_layers = params.getDouble("n_small_layers");
  bed_.n_large_layers = params.getDouble("n_large_layers");
  bed_.density = params.getDouble("density");
  bed_.packing_fraction = params.getDouble("packing_fraction");
  bed_.lattice_spacing = params.getDouble("lattice_spacing");
  bed_.bottom_diameter = params.getDouble("bottom_diameter");
  particles_ = provide<Particles>("particles");
  particles_->box = {params.getDouble("domain_length_x"), params.getDouble("domain_length_y")};
  classes_ = addBedClasses(*particles_, bed_);
}

void GranularBed::initialize(RunContext& context) {
  std::mt19937_64 generator(context.seed());
  const auto [small, large] = placeLooseBed(*particles_, bed_, classes_, generator);
  log().info("{} small ({:.3g} mm, {} layers) and {} large grains ({:.3g} mm, {} layers) over {} fixed", small,
             1e3 * bed_.d_small, bed_.n_small_layers, large, 1e3 * bed_.d_large, bed_.n_large_layers,
             particles_->size() - small - large);
  particles_->floor = particles_->lowestFixedHeight() - bed_.d_large;  // below: fell through the rough bottom
  particles_->ceiling = particles_->floor + 20.0 * bed_.height();       // above: thrown out of the flow
}

void registerGranularBed(Registrar& registrar) { registerType<GranularBed>(registrar); }

}  // namespace bedload::plugins
