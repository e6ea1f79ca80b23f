#include "bedload/data/fluid_profile.hpp"

#include "bedload/io/state_archive.hpp"

namespace bedload {

namespace {

template <class Self, class Visit>
void forEachArray(Self& fluid, Visit&& visit) {
  visit("velocity", fluid.velocity);
  visit("solid_fraction", fluid.solid_fraction);
  visit("eddy_viscosity", fluid.eddy_viscosity);
  visit("reynolds_stress", fluid.reynolds_stress);
  visit("shear_stress", fluid.shear_stress);
}

}  // namespace

void FluidProfile::saveState(const StateWriter& out) const {
  forEachArray(*this, [&out](const char* name, const auto& values) { out.put(name, values); });
}

void FluidProfile::restoreState(const StateReader& in) {
  in.expectLength("velocity", "fluid cells", velocity.size());
  forEachArray(*this, [&in](const char* name, auto& values) { in.get(name, values); });
}

}  // namespace bedload
