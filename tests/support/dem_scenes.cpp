#include "support/dem_scenes.hpp"

#include "bedload/core/params.hpp"
#include "bedload/beds/packing.hpp"

#include <stdexcept>

namespace bedload::test {

namespace {

ParamSet lawParams(double restitution, double friction, const std::string& rule) {
  ParamSet params;
  params.set("restitution", restitution);
  params.set("friction", friction);
  params.set("damping_calibration", std::string("time_step"));
  params.set("stiffness_rule", rule);
  params.set("stiffness_ratio", 1.0e4);
  params.set("max_pressure", 0.0);
  params.set("gravity", 9.81);
  params.set("slope", 0.0);
  params.set("fluid_density", 0.0);  // dry
  params.set("normal_stiffness", 1.0e4);
  params.set("tangential_ratio", 0.5);
  return params;
}

}  // namespace

std::shared_ptr<plugins::LinearSpringDashpot> springDashpot(double restitution, double friction,
                                                            double normal_stiffness, double tangential_ratio) {
  ParamSet params = lawParams(restitution, friction, "constant");
  params.set("normal_stiffness", normal_stiffness);
  params.set("tangential_ratio", tangential_ratio);
  return std::make_shared<plugins::LinearSpringDashpot>(params);
}

std::shared_ptr<plugins::LinearSpringDashpot> rigidGrainLaw(double restitution, double friction, double ratio,
                                                            const SceneWeight& weight) {
  ParamSet params = lawParams(restitution, friction, "rigid_grain");
  params.set("stiffness_ratio", ratio);
  params.set("gravity", weight.gravity);
  params.set("slope", weight.slope);
  params.set("fluid_density", weight.fluid_density);
  return std::make_shared<plugins::LinearSpringDashpot>(params);
}

DemSettings settingsWithGravity(const Eigen::Vector3d& gravity, double skin) {
  DemSettings settings;
  settings.gravity = gravity;
  settings.skin = skin;
  return settings;
}

Particles randomGas(std::size_t count, double size_ratio, std::size_t large_every, double box_length, double height,
                    double speed, std::mt19937_64& generator) {
  Particles particles;
  particles.box = {box_length, box_length};
  particles.walls = {{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()},
                     {Eigen::Vector3d(0.0, 0.0, height), -Eigen::Vector3d::UnitZ()}};
  const int small = particles.addClass({"small", kDiameter, kDensity, false});
  const int large = particles.addClass({"large", size_ratio * kDiameter, kDensity, false});
  const auto random = [&](double lo, double hi) { return lo + (hi - lo) * uniform01(generator); };
  for (std::size_t attempts = 0; particles.size() < count; ++attempts) {
    if (attempts > 1000 * count) throw std::runtime_error("randomGas: the box is too small for the spheres");
    const int c = particles.size() < count / large_every ? large : small;  // large first, while there is room
    const double r = 0.5 * particles.classes[static_cast<std::size_t>(c)].diameter;
    const Eigen::Vector3d x(random(0.0, box_length), random(0.0, box_length), random(r, height - r));
    bool free = true;
    for (std::size_t j = 0; j < particles.size() && free; ++j) {
      Eigen::Vector3d b = particles.position.col(static_cast<Eigen::Index>(j)) - x;
      b.x() -= box_length * std::nearbyint(b.x() / box_length);
      b.y() -= box_length * std::nearbyint(b.y() / box_length);
      free = b.norm() > r + particles.radius[j];
    }
    if (!free) continue;
    particles.add(c, x, speed * Eigen::Vector3d(random(-1, 1), random(-1, 1), random(-1, 1)));
  }
  return particles;
}

Particles jitteredListedGas(NeighbourList& neighbours, std::mt19937_64& generator) {
  Particles particles = randomGas(400, 2.0, 4, 0.04, 0.03, 0.1, generator);
  neighbours.update(particles, 0.0, true);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(particles.size()); ++i)
    particles.position.col(i) += 0.4 * kDiameter * Eigen::Vector3d(unit(generator), unit(generator), unit(generator));
  return particles;
}

}  // namespace bedload::test
