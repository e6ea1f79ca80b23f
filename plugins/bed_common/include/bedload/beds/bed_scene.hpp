// The geometry and forcing of a bedload scene (port type "bed_scene"), stated
// by the stage that prepares the bed (Chassagne et al. 2020, sec. II):
//
//   z = 0 is the top of the settled bed at rest; the rough fixed bottom lies
//   at z = fixed_bottom (about -H); the free surface at z = free_surface, the
//   water depth h_w = theta (rho_p / rho_f - 1) d_l / sin(a) (the Shields number
//   theta on d_l) above the bed top it is measured from: z = 0, or the nominal
//   top of the layer rule (z = nominal_top); the interface between the large
//   and the small grains at rest at z_i = -N_l d_l.
//
// The fluid spans [fixed_bottom, free_surface]; profiles and the dimensionless numbers
// read d_l and the densities from here. The geometry is known once the bed
// has settled (the producer's initialize), so consumers read it in theirs.
#pragma once

#include <cmath>
#include <string_view>

#include "bedload/core/component.hpp"

namespace bedload {

class BedScene : public PortData {
 public:
  static constexpr std::string_view type_name = "bed_scene";
  std::string_view typeName() const override { return type_name; }

  double theta = 0.0;            // Shields number on d_l
  double water_depth = 0.0;      // h_w, from theta (m)
  double free_surface = 0.0;     // z of the free surface: h_w above the top it is measured from (m)
  double nominal_top = 0.0;      // z of the bed top the layer rule promises (m)
  double fixed_bottom = 0.0;     // z of the base of the rough fixed bottom (m)
  double bed_height = 0.0;       // H = N_s d_s + N_l d_l (m)
  double interface_depth = 0.0;  // z_i = -N_l d_l (m)
  double d_small = 0.0, d_large = 0.0;  // (m)
  double packing_fraction = 0.0;        // phi_max of the layer rule (N layers of a class fill N d at phi_max)
  double density = 0.0, fluid_density = 0.0;  // rho_p, rho_f (kg/m^3)
  double gravity = 0.0, slope = 0.0;          // |g| (m/s^2), tan(a)
  bool settled = false;          // the geometry is final (set in the producer's initialize)

  // h_w of a Shields number: theta (rho_p / rho_f - 1) d / sin(a).
  static double waterDepth(double theta, double density_ratio, double diameter, double slope) {
    return theta * (density_ratio - 1.0) * diameter / std::sin(std::atan(slope));
  }
};

}  // namespace bedload
