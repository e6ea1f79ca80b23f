// The contact law and the DEM integrator against closed forms.
//  - Restitution of the clipped spring-dashpot: the closed form (restitution.hpp)
//    against an RK4 integration of the contact ODE at 1e5 steps per contact
//    (to 1e-8), and the naive closed form's 0.55 for 0.5.
//  - Binary collisions through the shipped stages (sphere_pair, dem,
//    collision_probe): measured e_n within 0.1 % (the issue asks 0.5 %; a 2 %
//    change of c_n moves e_n by 0.2 % at e = 0.9 and 0.7 % at e = 0.5) and the
//    contact duration within 0.1 % of the ODE's, for a mobile and a fixed partner.
//  - Second order: the restitution error drops 4x (3.3 to 4.7) as dt halves.
//  - Sliding on a wall: deceleration mu g and final rolling speed 5/7 v0
//    (within 0.3 %: a 2 % change of mu or of the inertia 2/5 m r^2 fails), and
//    |F_t| <= mu F_n at every step.
//  - Oblique impact in full sliding: spin 5 mu (1 + e) v_n / (2 r) within 1 % (a 2 % change of mu fails).
//  - Periodicity: a contact across each periodic boundary gives the force of
//    the same contact inside the box, to rounding.
//  - The rigid-grain rule's P_max: the buoyant weight of the planned mobile
//    grains per unit area, to rounding (counting the fixed class, dropping the
//    fluid or the slope fails), and for a bed of the layer rule the paper's
//    (rho_p - rho_f) phi_max g cos(a) H within the rounding of the counts.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "bedload/beds/packing.hpp"
#include "bedload/runtime/simulation.hpp"
#include "contact_spring_dashpot/restitution.hpp"
#include "support/collisions.hpp"
#include "support/dem_scenes.hpp"

namespace bedload {
namespace {

using plugins::clippedCollision;
using plugins::dampingRatioForRestitution;

// Restitution and w0 t_c of the clipped oscillator by RK4 (the independent reference).
plugins::ClippedCollision integrateContactOde(double zeta) {
  const int steps_per_unit = 100000;
  const double h = 1.0 / steps_per_unit;
  double x = 0.0, v = 1.0, t = 0.0;  // units: w0 = 1, v0 = 1
  const auto acceleration = [zeta](double position, double velocity) { return -position - 2.0 * zeta * velocity; };
  while (true) {
    const double k1x = v, k1v = acceleration(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v);
    const double nx = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double nv = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double force = x + 2.0 * zeta * v, next_force = nx + 2.0 * zeta * nv;
    if (next_force <= 0.0) {  // the force reaches zero within this step: interpolate
      const double s = force / (force - next_force);
      return {-(v + s * (nv - v)), t + s * h};
    }
    x = nx, v = nv, t += h;
  }
}

TEST(ClippedRestitution, ClosedFormMatchesTheContactOde) {
  for (const double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const double zeta = dampingRatioForRestitution(e);
    const auto exact = clippedCollision(zeta);
    const auto ode = integrateContactOde(zeta);
    EXPECT_NEAR(exact.restitution, e, 1e-12);
    EXPECT_NEAR(ode.restitution, e, 1e-8) << "e = " << e;
    EXPECT_NEAR(ode.duration_times_w0, exact.duration_times_w0, 1e-8) << "e = " << e;
  }
}

TEST(ClippedRestitution, NaiveDampingMeasuresAboutFiftyFivePercent) {
  // zeta from e = exp(-pi zeta / sqrt(1 - zeta^2)) ignores the clipping.
  const double log_e = std::log(0.5);
  const double naive_zeta = -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
  EXPECT_NEAR(clippedCollision(naive_zeta).restitution, 0.55, 0.01);
  EXPECT_NEAR(integrateContactOde(naive_zeta).restitution, 0.55, 0.01);
}

// The engine's discrete collision restitutes e on average over the impact
// phases with the damping calibrated for its step (w0 dt = 0.543 is 0.2 t_c at
// e = 0.5); the continuous-time damping gives 0.450 there, the bias the
// calibration removes (workflows.restitution_phases runs the engine itself).
TEST(DiscreteRestitution, TheCalibratedDampingRestitutesEOnAverageAtTheStep) {
  for (const double h : {0.05, 0.3, 0.2 * clippedCollision(dampingRatioForRestitution(0.5)).duration_times_w0}) {
    for (const double e : {0.3, 0.5, 0.8}) {
      const double zeta = plugins::dampingRatioForRestitutionAtStep(e, h);
      EXPECT_NEAR(plugins::meanDiscreteRestitution(zeta, h), e, 1e-9) << "w0 dt = " << h << ", e = " << e;
    }
  }
  const double h = 0.2 * clippedCollision(dampingRatioForRestitution(0.5)).duration_times_w0;
  EXPECT_NEAR(plugins::meanDiscreteRestitution(dampingRatioForRestitution(0.5), h), 0.450, 1e-3);
}

TEST(DiscreteRestitution, AVanishingStepGivesTheContinuousCollision) {
  for (const double e : {0.3, 0.5, 0.8}) {
    const double zeta = dampingRatioForRestitution(e);
    EXPECT_NEAR(plugins::meanDiscreteRestitution(zeta, 1.0e-3), e, 1e-4) << "e = " << e;
    EXPECT_NEAR(plugins::dampingRatioForRestitutionAtStep(e, 1.0e-3), zeta, 1e-3 * zeta) << "e = " << e;
    EXPECT_EQ(plugins::dampingRatioForRestitutionAtStep(e, 0.0), zeta);
  }
}

TEST(DiscreteRestitution, AStepBeyondTheDashpotsStableRangeIsRefused) {
  EXPECT_THROW(plugins::dampingRatioForRestitutionAtStep(0.5, 1.5), std::invalid_argument);
  EXPECT_EQ(plugins::dampingRatioForRestitutionAtStep(1.0, 1.5), 0.0);  // no dashpot to calibrate
}

// The paper's law (e_n, mu 0.4, k_n = 1e4 P_max d at P_max = 460 Pa), 0.5 m/s.
test::Collision collide(double e, const std::string& partner, double angle_deg = 0.0, double fraction = 0.01) {
  test::CollisionSetup setup;
  setup.law_params = "restitution: " + std::to_string(e) + ", friction: 0.4, max_pressure: 460.0";
  setup.partner = partner;
  setup.angle_deg = angle_deg;
  setup.time_step_fraction = fraction;
  return test::collide(setup);
}

TEST(BinaryCollision, RestitutionAndDurationForMobileAndFixedPartners) {
  for (const std::string partner : {"sphere", "fixed_sphere"}) {
    for (const double e : {0.3, 0.5, 0.7, 0.9}) {
      const test::Collision run = collide(e, partner);
      EXPECT_NEAR(run.restitution, e, 1e-3 * e) << partner << ", e = " << e;
      // The fixed partner doubles the reduced mass: the contact lasts sqrt(2) t_c.
      const double expected_duration = (partner == "sphere" ? 1.0 : std::sqrt(2.0)) * run.contact_time;
      EXPECT_NEAR(run.duration, expected_duration, 1e-3 * expected_duration) << partner << ", e = " << e;
    }
  }
}

TEST(BinaryCollision, ContactTimeIsTheOdesForTheRigidGrainStiffness) {
  // k_n = 1e4 P_max d with P_max = 460 Pa, m_eff = m / 2.
  const double k = 1.0e4 * 460.0 * test::kDiameter;
  const double m = ParticleClass{"sphere", test::kDiameter, test::kDensity, false}.mass();
  const double w0 = std::sqrt(k / (0.5 * m));
  const test::Collision run = collide(0.5, "sphere");
  const double expected = integrateContactOde(dampingRatioForRestitution(0.5)).duration_times_w0 / w0;
  EXPECT_NEAR(run.contact_time, expected, 1e-7 * expected);
  EXPECT_NEAR(run.duration, expected, 1e-3 * expected);
}

TEST(BinaryCollision, SecondOrderInTheTimeStep) {
  for (const std::string partner : {"sphere", "wall"}) {
    const double coarse = std::abs(collide(0.3, partner, 0.0, 0.04).restitution - 0.3);
    const double medium = std::abs(collide(0.3, partner, 0.0, 0.02).restitution - 0.3);
    const double fine = std::abs(collide(0.3, partner, 0.0, 0.01).restitution - 0.3);
    EXPECT_GT(coarse / medium, 3.3) << partner;
    EXPECT_LT(coarse / medium, 4.7) << partner;
    EXPECT_GT(medium / fine, 3.3) << partner;
    EXPECT_LT(medium / fine, 4.7) << partner;
  }
}

TEST(BinaryCollision, ObliqueImpactOnAWallSpinsAtTheSlidingValue) {
  // Full sliding through the contact (tan(angle) > 7/2 mu (1 + e)): the tangential
  // impulse is mu (1 + e) m v_n, so w = 5 mu (1 + e) v_n / (2 r). Two small
  // departures of the model remain: the tangential spring sticks briefly after
  // the dashpot's first push (negligible at e = 0.9, 1 % at e = 0.5) and the
  // lever arm is r - delta (-0.3 %).
  const double e = 0.9, angle = 80.0;
  const double v_n = 0.5 * std::cos(angle * std::numbers::pi / 180.0);
  const test::Collision run = collide(e, "wall", angle);
  const double expected = 5.0 * 0.4 * (1.0 + e) * v_n / test::kDiameter;
  EXPECT_NEAR(run.angular_velocity, expected, 0.01 * expected);
  EXPECT_NEAR(run.restitution, e, 1e-3 * e);
}

// A sphere resting on a wall (at its static overlap), launched sliding without spin.
struct SlidingRun {
  double velocity_at_quarter, final_velocity, worst_coulomb_ratio;
};

SlidingRun slide(double v0, double friction) {
  const double g = 9.81, k = 2.0e4;
  Particles particles;
  particles.box = {0.05, 0.05};
  particles.walls.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()});
  particles.addClass({"sphere", test::kDiameter, test::kDensity, false});
  const double m = ParticleClass{"sphere", test::kDiameter, test::kDensity, false}.mass();
  particles.add(0, Eigen::Vector3d(0.01, 0.01, 0.5 * test::kDiameter - m * g / k), Eigen::Vector3d(v0, 0.0, 0.0));
  auto law = test::springDashpot(0.5, friction, k);
  law->prepare(particles);
  DemEngine engine(particles, law, test::settingsWithGravity(Eigen::Vector3d(0.0, 0.0, -g)));
  engine.initialize();
  const double dt = 0.02 * law->binaryContactTime(0.5 * test::kDiameter, m, INFINITY, INFINITY, v0);
  const double sliding_time = 2.0 * v0 / (7.0 * friction * g);
  SlidingRun run{0.0, 0.0, 0.0};
  const auto steps = static_cast<std::int64_t>(3.0 * sliding_time / dt);
  const std::int64_t quarter = static_cast<std::int64_t>(0.25 * sliding_time / dt);
  double rolling_sum = 0.0;
  std::int64_t rolling_samples = 0;
  for (std::int64_t step = 1; step <= steps; ++step) {
    engine.step(dt, step);
    const Eigen::Vector3d contact = particles.force.col(0) - m * Eigen::Vector3d(0.0, 0.0, -g);
    if (contact.z() > 0.0)
      run.worst_coulomb_ratio = std::max(run.worst_coulomb_ratio, contact.head<2>().norm() / (friction * contact.z()));
    if (step == quarter) run.velocity_at_quarter = particles.velocity(0, 0);
    if (static_cast<double>(step) * dt > 2.0 * sliding_time) {
      rolling_sum += particles.velocity(0, 0);
      ++rolling_samples;
    }
  }
  run.final_velocity = rolling_sum / static_cast<double>(rolling_samples);
  return run;
}

TEST(Sliding, DeceleratesAtMuGAndEndsRollingAtFiveSevenths) {
  const double v0 = 0.5, mu = 0.4, g = 9.81;
  const SlidingRun run = slide(v0, mu);
  const double sliding_time = 2.0 * v0 / (7.0 * mu * g);
  const double expected_quarter = v0 - mu * g * 0.25 * sliding_time;
  EXPECT_NEAR(v0 - run.velocity_at_quarter, v0 - expected_quarter, 3e-3 * (v0 - expected_quarter));
  EXPECT_NEAR(run.final_velocity, 5.0 / 7.0 * v0, 3e-3 * 5.0 / 7.0 * v0);
  EXPECT_LE(run.worst_coulomb_ratio, 1.0 + 1e-12);
  EXPECT_GT(run.worst_coulomb_ratio, 0.999);  // it did slide at the limit
}

// The force on sphere 0 from one overlapping pair, sphere 1 displaced by `offset`.
Eigen::Vector3d pairForce(const Eigen::Vector3d& x0, const Eigen::Vector3d& offset) {
  Particles particles;
  particles.box = {0.03, 0.024};
  particles.addClass({"sphere", test::kDiameter, test::kDensity, false});
  particles.add(0, x0, Eigen::Vector3d(0.1, -0.05, 0.02));
  particles.add(0, x0 + offset, Eigen::Vector3d(-0.02, 0.03, 0.0));
  particles.angular_velocity.col(0) = Eigen::Vector3d(3.0, -1.0, 2.0);
  auto law = test::springDashpot(0.5, 0.4, 2.0e4);
  law->prepare(particles);
  DemEngine engine(particles, law, test::settingsWithGravity(Eigen::Vector3d::Zero()));
  engine.initialize();
  for (int step = 1; step <= 5; ++step) engine.step(1.0e-6, step);
  return particles.force.col(0);
}

TEST(Periodicity, AContactAcrossEachBoundaryGivesTheInsideForce) {
  const Eigen::Vector3d offset(0.0029, 0.0004, -0.0003);
  const Eigen::Vector3d inside = pairForce(Eigen::Vector3d(0.015, 0.012, 0.01), offset);
  ASSERT_GT(inside.norm(), 0.0);
  for (const Eigen::Vector3d& x0 : {Eigen::Vector3d(0.0295, 0.012, 0.01), Eigen::Vector3d(0.015, 0.0238, 0.01),
                                    Eigen::Vector3d(0.0295, 0.0238, 0.01)}) {
    const Eigen::Vector3d across = pairForce(x0, offset);
    EXPECT_LT((across - inside).norm(), 1e-9 * inside.norm()) << "at " << x0.transpose();
  }
}

// Two spheres pressed together and sheared: the tangential spring is loaded
// (sticking) when the list is rebuilt at every step (skin ~ 0) or rarely.
Eigen::Matrix3Xd shearedPair(double skin_ratio, std::int64_t* rebuilds) {
  Particles particles;
  particles.box = {0.05, 0.05};
  particles.addClass({"sphere", test::kDiameter, test::kDensity, false});
  particles.add(0, Eigen::Vector3d(0.02, 0.02, 0.0100), Eigen::Vector3d(0.02, 0.0, -0.01));
  particles.add(0, Eigen::Vector3d(0.02, 0.02, 0.0100 - 0.99 * test::kDiameter), Eigen::Vector3d(-0.02, 0.0, 0.01));
  auto law = test::springDashpot(0.5, 0.8, 2.0e4);
  law->prepare(particles);
  DemEngine engine(particles, law, test::settingsWithGravity(Eigen::Vector3d::Zero(), skin_ratio * test::kDiameter));
  engine.initialize();
  for (int step = 1; step <= 400; ++step) engine.step(1.0e-6, step);
  *rebuilds = engine.neighbours().rebuildCount();
  return particles.velocity;
}

TEST(ContactHistory, SurvivesNeighbourListRebuilds) {
  std::int64_t rare = 0, every_step = 0;
  const Eigen::Matrix3Xd reference = shearedPair(0.3, &rare);
  const Eigen::Matrix3Xd rebuilt = shearedPair(1e-9, &every_step);
  ASSERT_LE(rare, 2);
  ASSERT_GE(every_step, 300);
  EXPECT_LT((rebuilt - reference).norm(), 1e-12 * reference.norm());
  // The spring matters: without history (frictionless) the tangential motion differs.
  EXPECT_GT(std::abs(reference(0, 0) - 0.02), 1e-4);
}

TEST(RigidGrainRule, MaxPressureIsTheBuoyantWeightOfThePlannedGrainsPerArea) {
  Particles scene;
  scene.box = {0.03, 0.024};
  scene.addClass({"bottom", 3.0e-3, 2500.0, true, 80});  // fixed: carries, does not load
  scene.addClass({"small", 3.0e-3, 2500.0, false, 500});
  scene.addClass({"large", 6.0e-3, 2650.0, false, 40});
  const test::SceneWeight weight{9.81, 0.1, 1000.0};
  auto law = test::rigidGrainLaw(0.5, 0.4, 1.0e4, weight);
  law->prepare(scene);
  const double g_normal = 9.81 * std::cos(std::atan(0.1));
  const double expected = (500.0 * 1500.0 * scene.classes[1].volume() + 40.0 * 1650.0 * scene.classes[2].volume()) *
                          g_normal / scene.box.area();
  EXPECT_NEAR(law->maxPressure(), expected, 1e-12 * expected);
  EXPECT_NEAR(law->normalStiffness(1.5e-3, 1.5e-3), 1.0e4 * expected * 3.0e-3, 1e-9 * 1.0e4 * expected * 3.0e-3);
  const auto constants = law->resolvedConstants();
  ASSERT_EQ(constants.size(), 2u);
  EXPECT_EQ(constants[0], std::make_pair(std::string("damping_calibrated_for_step"), 1.0));
  EXPECT_EQ(constants[1], std::make_pair(std::string("max_pressure"), law->maxPressure()));
}

TEST(RigidGrainRule, ABedOfTheLayerRuleGivesThePapersMaxPressure) {
  BedLayers bed;  // 3 mm under 6 mm grains, phi_max 0.61
  bed.n_small_layers = 4.5;
  bed.n_large_layers = 2.0;
  Particles scene;
  scene.box = {0.09, 0.09};
  addBedClasses(scene, bed);
  auto law = test::rigidGrainLaw(0.5, 0.4, 1.0e4, {9.81, 0.1, 1000.0});
  law->prepare(scene);
  const double paper = (2500.0 - 1000.0) * 0.61 * 9.81 * std::cos(std::atan(0.1)) * bed.height();
  // Each count rounds to a whole grain: at most half a grain of each class (cos(a) alone is 0.5 %).
  const double rounding = 0.5 * (scene.classes[1].volume() + scene.classes[2].volume()) /
                          (0.61 * scene.box.area() * bed.height());
  EXPECT_NEAR(law->maxPressure(), paper, rounding * paper);
}

TEST(RigidGrainRule, AWeightlessSceneNeedsAGivenPressure) {
  Particles scene;
  scene.box = {0.03, 0.03};
  scene.addClass({"sphere", 3.0e-3, 2500.0, false, 2});
  EXPECT_THROW(test::rigidGrainLaw(0.5, 0.4, 1.0e4, {0.0, 0.0, 0.0})->prepare(scene), std::invalid_argument);
  EXPECT_THROW(test::rigidGrainLaw(0.5, 0.4, 1.0e4, {9.81, 0.0, 2500.0})->prepare(scene), std::invalid_argument);
}

}  // namespace
}  // namespace bedload
