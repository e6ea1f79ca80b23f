// Velocity fluctuation interface (kind `velocity_fluctuation`): the turbulent
// velocity u' a grain sees on top of the mean 1-D flow, as a random walk of
// discrete eddies. An eddy gives the grain a fluctuation and a lifetime; the
// fluid-force stage keeps it until it expires and then draws the next one, so
// the drag becomes f_D = beta_p (u_p e_x + u' - v_p). The fluid itself stays 1-D:
// only the streamwise drag is exchanged with it.
//
// The random numbers are counter-based (eddyNormals): a grain's k-th eddy is a
// function of the run's seed, the grain's id and k alone, so a run is the same
// on any thread count and a restart needs only each grain's draw count.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"
#include "bedload/interfaces/drag_closure.hpp"

namespace bedload {

class BEDLOAD_API VelocityFluctuation : public Closure {
 public:
  static constexpr Kind kind = Kind::VelocityFluctuation;

  // What the grain's place in the flow gives the model.
  struct Site {
    double height = 0.0;           // z of the grain's centre (m)
    double free_surface = 0.0;     // z of the fluid's top (m)
    double reynolds_stress = 0.0;  // R_xz of the cell holding the centre (Pa)
  };
  struct Eddy {
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // u' (m/s)
    double lifetime = 0.0;                              // s
  };

  // False for a model that never gives an eddy (`none`): the stage then skips the eddies altogether.
  virtual bool fluctuates() const { return true; }
  // Whether the model gives a grain at `site` an eddy (cheap; called for every grain whose eddy expired).
  virtual bool inFlow(const Site& site) const = 0;
  // The eddy of a grain in the flow, from three independent standard normal numbers.
  virtual Eddy draw(const Site& site, const FluidProperties& fluid, const std::array<double, 3>& normals) const = 0;
};

// Three independent standard normal numbers, a function of (seed, grain id, draw) alone
// (SplitMix64 hashing and the Box-Muller transform).
BEDLOAD_API std::array<double, 3> eddyNormals(std::uint64_t seed, std::int64_t grain, std::int64_t draw);

}  // namespace bedload
