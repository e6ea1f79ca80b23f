// Small DEM scenes for tests, built directly on the engine (no workflow).
#pragma once

#include <memory>
#include <random>

#include "bedload/data/particles.hpp"
#include "bedload/dem/engine.hpp"
#include "bedload/dem/neighbour_list.hpp"
#include "contact_spring_dashpot/linear_spring_dashpot.hpp"

namespace bedload::test {

constexpr double kDiameter = 3.0e-3, kDensity = 2500.0;

// The paper's law with the constant-stiffness rule (k_n given).
std::shared_ptr<plugins::LinearSpringDashpot> springDashpot(double restitution, double friction,
                                                            double normal_stiffness, double tangential_ratio = 0.5);
// What the rigid-grain rule weighs the planned grains with.
struct SceneWeight {
  double gravity = 9.81, slope = 0.0, fluid_density = 0.0;  // dry by default
};
// The paper's law with the rigid-grain rule k_n = ratio P_max d_ij (P_max: the planned grains' weight).
std::shared_ptr<plugins::LinearSpringDashpot> rigidGrainLaw(double restitution, double friction, double ratio,
                                                            const SceneWeight& weight = {});

DemSettings settingsWithGravity(const Eigen::Vector3d& gravity, double skin = 0.3 * kDiameter);

// Spheres of two sizes (one in `large_every` large, placed first) at random
// non-overlapping positions in a periodic box between walls at z = 0 and
// z = height, with random velocities of scale `speed`.
Particles randomGas(std::size_t count, double size_ratio, std::size_t large_every, double box_length, double height,
                    double speed, std::mt19937_64& generator);

// The contact kernels' test gas: 400 spheres of 3 and 6 mm (one in four large)
// in a 40 mm box 30 mm high, listed by `neighbours` (its skin must be wide),
// then each moved by up to 0.4 d along each axis, so that many listed pairs
// overlap and some separate. Velocities are left at randomGas's.
Particles jitteredListedGas(NeighbourList& neighbours, std::mt19937_64& generator);

}  // namespace bedload::test
