#include "surface_diameter.hpp"

#include <algorithm>

#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

void checkDiameters(const ParamSet& params, std::vector<ParamIssue>& issues) {
  if (params.getDouble("d_small") >= params.getDouble("d_large"))
    issues.push_back({"d_large", "d_large must exceed d_small for a surface diameter between them"});
}

// Integral over z >= 0 of a slice column (the slice that straddles 0 counts by its part above).
double integralAboveZero(const Profiles& profiles, const Profiles::Column* column) {
  if (!column) return 0.0;
  const auto& faces = profiles.grid.faces();
  double integral = 0.0;
  for (std::size_t k = 0; k + 1 < faces.size(); ++k)
    integral += column->values[k] * std::max(0.0, faces[k + 1] - std::max(faces[k], 0.0));
  return integral;
}

}  // namespace

ParamDecl SurfaceDiameter::validParams() {
  ParamDecl decl("Mean grain diameter above z = 0 from the per-class solid fractions (d_surf, dbar_surf)");
  decl.addDouble("d_small", "small diameter d_s").unit("m").defaultValue(3.0e-3).greaterThan(0.0);
  decl.addDouble("d_large", "large diameter d_l").unit("m").defaultValue(6.0e-3).greaterThan(0.0);
  decl.addString("small_class", "class name of the small grains").defaultValue(std::string("small"));
  decl.addString("large_class", "class name of the large grains").defaultValue(std::string("large"));
  decl.addDouble("average_start", "samples from this time on enter the mean").unit("s").defaultValue(0.0).atLeast(0.0);
  decl.addCrossCheck(checkDiameters);
  return decl;
}

Ports SurfaceDiameter::ports() {
  return Ports().input<Profiles>("profiles", "slice profiles with phi_<class> columns (volume_slices)");
}

SurfaceDiameter::SurfaceDiameter(const ParamSet& params)
    : d_small_(params.getDouble("d_small")),
      d_large_(params.getDouble("d_large")),
      average_start_(params.getDouble("average_start")),
      small_column_("phi_" + params.getString("small_class")),
      large_column_("phi_" + params.getString("large_class")) {}

void SurfaceDiameter::execute(RunContext& context) {
  if (!context.averagesOpen(context.time(), average_start_)) return;
  const Profiles& profiles = input<Profiles>("profiles");
  small_integral_ += integralAboveZero(profiles, profiles.find(small_column_));
  large_integral_ += integralAboveZero(profiles, profiles.find(large_column_));
}

double SurfaceDiameter::surfaceDiameter() const {
  const double total = small_integral_ + large_integral_;
  return total > 0.0 ? (small_integral_ * d_small_ + large_integral_ * d_large_) / total : 0.0;
}

void SurfaceDiameter::finalize(RunContext& context) {
  if (small_integral_ + large_integral_ <= 0.0) return;
  const double d = surfaceDiameter();
  context.summary()["dsurf"] = d;
  context.summary()["dsurf_bar"] = (d - d_small_) / (d_large_ - d_small_);
}

void SurfaceDiameter::saveState(const StateWriter& out) const {
  out.put("small_integral", small_integral_);
  out.put("large_integral", large_integral_);
}

void SurfaceDiameter::restoreState(const StateReader& in, RunContext&) {
  small_integral_ = in.getDouble("small_integral");
  large_integral_ = in.getDouble("large_integral");
}

void registerSurfaceDiameter(Registrar& registrar) { registerType<SurfaceDiameter>(registrar); }

}  // namespace bedload::plugins
