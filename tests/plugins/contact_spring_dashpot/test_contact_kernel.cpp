// The vectorised contact kernel (pairwise_contact_law.hpp) against a plain
// loop that evaluates the same law one pair at a time, written here with Eigen
// from the kernel's documented geometry: over a jittered bidisperse gas
// (1,300 listed pairs, so many batches of 64 with partial last ones, a
// sixth of them touching, springs both sticking and at the Coulomb limit),
// the particle forces and torques, each pair's force and history and the
// statistics agree to 1e-12 of their scale. A lane that reads another pair's
// data, a history written to the wrong pair or a force added to the wrong
// particle moves a result by its own size, so it fails.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "bedload/dem/neighbour_list.hpp"
#include "support/dem_scenes.hpp"

namespace bedload {
namespace {

struct KernelScene {
  Particles particles;
  Eigen::Matrix3Xd velocity, angular_velocity, step_velocity, step_angular_velocity;
  NeighbourList neighbours{0.6 * test::kDiameter, 0.0, plugins::LinearSpringDashpot::history_size};
};

// A gas of 3 and 6 mm spheres, listed, then jittered so that many listed pairs
// overlap, with random velocities, spins and tangential springs.
void prepareScene(KernelScene& scene, std::mt19937_64& generator) {
  scene.particles = test::jitteredListedGas(scene.neighbours, generator);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto random = [&](double scale) -> Eigen::Vector3d {
    return scale * Eigen::Vector3d(unit(generator), unit(generator), unit(generator));
  };
  const auto n = static_cast<Eigen::Index>(scene.particles.size());
  scene.velocity.resize(3, n);
  scene.angular_velocity.resize(3, n);
  scene.step_velocity.resize(3, n);
  scene.step_angular_velocity.resize(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    scene.velocity.col(i) = random(0.2);
    scene.angular_velocity.col(i) = random(100.0);
    scene.step_velocity.col(i) = random(0.2);
    scene.step_angular_velocity.col(i) = random(100.0);
  }
  ContactPairs& pairs = scene.neighbours.pairs();
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const Eigen::Vector3d spring = random(c % 3 == 0 ? 1e-4 : 1e-7);  // sliding or sticking
    for (Eigen::Index r = 0; r < 3; ++r) pairs.history(r, static_cast<Eigen::Index>(c)) = spring[r];
  }
  pairs.force.setConstant(1.0);  // stale values: apart pairs must be cleared
}

struct Expected {
  Eigen::Matrix3Xd force, torque, pair_force, history;
  ContactStatistics statistics;
};

Vec3 vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eigen(const Vec3& v) { return {v.x, v.y, v.z}; }

// The law one pair at a time, with the kernel's documented geometry.
Expected pairByPair(const KernelScene& scene, const plugins::LinearSpringDashpot& law, double dt) {
  const Particles& p = scene.particles;
  const ContactPairs& pairs = scene.neighbours.pairs();
  const auto n = static_cast<Eigen::Index>(p.size());
  Expected out{Eigen::Matrix3Xd::Zero(3, n), Eigen::Matrix3Xd::Zero(3, n),
               Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(pairs.size())), pairs.history.leftCols(static_cast<Eigen::Index>(pairs.size())), {}};
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const auto col = static_cast<Eigen::Index>(c);
    const Eigen::Index i = pairs.first[c], j = pairs.second[c];
    const double ri = p.radius[static_cast<std::size_t>(i)], rj = p.radius[static_cast<std::size_t>(j)];
    const Eigen::Vector3d b = p.position.col(j) + Eigen::Vector3d(pairs.shift_x[c] * p.box.length_x,
                                                                   pairs.shift_y[c] * p.box.length_y, 0.0) -
                              p.position.col(i);
    if (b.norm() > ri + rj) {
      out.history.col(col).setZero();
      continue;
    }
    const Eigen::Vector3d normal = b.normalized();
    const double overlap = ri + rj - b.norm();
    const double arm_i = ri - 0.5 * overlap, arm_j = rj - 0.5 * overlap;
    const auto relative = [&](const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xd& w) {
      return vec(v.col(i) - v.col(j) + (arm_i * w.col(i) + arm_j * w.col(j)).cross(normal));
    };
    const ContactPoint contact{vec(normal), overlap, relative(scene.velocity, scene.angular_velocity),
                               relative(scene.step_velocity, scene.step_angular_velocity)};
    const auto& ci = p.classes[static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(i)])];
    const auto& cj = p.classes[static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(j)])];
    const auto constants = law.constantsOf({ri, rj, ci.inverseMass() + cj.inverseMass(), dt});
    ContactHistory<3> history;
    history.setVector(vec(out.history.col(col)));
    double energy = 0.0;
    const Eigen::Vector3d force = eigen(law.contactForce(contact, constants, dt, history, energy));
    out.history.col(col) = eigen(history.vector());
    out.pair_force.col(col) = force;
    out.force.col(i) += force;
    out.force.col(j) -= force;
    out.torque.col(i) += arm_i * normal.cross(force);
    out.torque.col(j) += arm_j * normal.cross(force);
    out.statistics.touching += 1;
    out.statistics.elastic_energy += energy;
    out.statistics.max_overlap = std::max(out.statistics.max_overlap, overlap);
  }
  return out;
}

void expectClose(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, const char* what) {
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff()) << what;
}

TEST(ContactKernel, BatchedLanesGiveThePairByPairForces) {
  std::mt19937_64 generator(7);
  KernelScene scene;
  prepareScene(scene, generator);
  auto law = test::springDashpot(0.5, 0.4, 2.0e4);
  law->prepare(scene.particles);
  const double dt = 1.0e-6;
  law->setTimeStep(dt);
  const Expected expected = pairByPair(scene, *law, dt);
  const auto pair_count = static_cast<Eigen::Index>(scene.neighbours.pairs().size());
  ASSERT_GT(pair_count, 5 * 64);
  ASSERT_GT(expected.statistics.touching, static_cast<std::size_t>(pair_count / 8));

  ContactAccumulator out;
  out.force.setZero(3, static_cast<Eigen::Index>(scene.particles.size()));
  out.torque.setZero(3, static_cast<Eigen::Index>(scene.particles.size()));
  const ContactKinematics state{scene.particles, scene.velocity, scene.angular_velocity, scene.step_velocity,
                                scene.step_angular_velocity, dt};
  ContactPairs& pairs = scene.neighbours.pairs();
  law->addPairForces(state, pairs, 0, pairs.size(), out);

  expectClose(out.force, expected.force, "particle forces");
  expectClose(out.torque, expected.torque, "particle torques");
  expectClose(pairs.force.leftCols(pair_count), expected.pair_force, "pair forces");
  expectClose(pairs.history.leftCols(pair_count), expected.history, "tangential springs");
  EXPECT_EQ(out.statistics.touching, expected.statistics.touching);
  EXPECT_NEAR(out.statistics.elastic_energy, expected.statistics.elastic_energy, 1e-12 * expected.statistics.elastic_energy);
  EXPECT_NEAR(out.statistics.max_overlap, expected.statistics.max_overlap, 1e-15);
}

}  // namespace
}  // namespace bedload
