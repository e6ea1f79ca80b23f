// The hertz_mindlin contact law against closed forms (shipped stages: sphere_pair, dem, collision_probe).
//  - Tsuji's damping: the elastic Hertz duration s_c(0) = 2 (5/4)^(2/5) (2/5) B(2/5, 1/2) to 1e-9.
//  - Contact duration of an elastic collision against t_c = 2.8683 (m*^2 / (E*^2 R* v))^(1/5)
//    at 0.05, 0.5 and 3 m/s (a 60-fold speed range, 2.27-fold in t_c), within 0.3 %: the
//    v^-1/5 law. A linear spring (no speed dependence) or an exponent 5/4 fails.
//  - Measured restitution at e_n 0.3, 0.6 and 0.9, each at 0.1 and 2 m/s, within 0.3 %: Tsuji's
//    delta^(1/4) damping makes e independent of the speed; a constant c_n set for 0.6 at
//    1 m/s gives 0.46 at 0.1 m/s and 0.64 at 2 m/s (the same contact ODE, RK4).
//  - Oblique impact on a wall in full sliding: spin 5 mu (1 + e) v_n / (2 r) within 1 %.
//  - Oblique impact in the sticking regime (10 degrees, mu = 2; cf. Maw, Barber & Fawcett
//    1976): rebound tangential velocity (within 0.5 % of the impact's) and spin (within 1 %)
//    against an independent fine-step integration of the same contact equations (Hertz +
//    Tsuji normal, Mindlin k_t = 8 G* sqrt(R* delta), Coulomb cap); they agree to 2e-5 and
//    5e-4. The spin is the sensitive part: with k_t 10 % stiffer the reference's spin falls
//    from 4.63 to 0.67 rad/s and its tangential velocity moves by 3.8 % of the impact's.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact_hertz_mindlin/tsuji_damping.hpp"
#include "support/collisions.hpp"

namespace bedload {
namespace {

constexpr double kYoung = 1.0e8, kPoisson = 0.3, kDiameter = 3.0e-3, kDensity = 2500.0;

double sphereMass() { return kDensity * std::numbers::pi * std::pow(kDiameter, 3) / 6.0; }
double effectiveModulus() { return kYoung / (2.0 * (1.0 - kPoisson * kPoisson)); }

std::string lawParams(double e, double friction) {
  return "young_modulus: " + std::to_string(kYoung) + ", poisson_ratio: " + std::to_string(kPoisson) +
         ", restitution: " + std::to_string(e) + ", friction: " + std::to_string(friction);
}

test::Collision hertzCollision(double e, double v, const std::string& partner = "sphere", double angle_deg = 0.0,
                               double friction = 0.4) {
  test::CollisionSetup setup;
  setup.law = "hertz_mindlin";
  setup.law_params = lawParams(e, friction);
  setup.partner = partner;
  setup.impact_velocity = v;
  setup.angle_deg = angle_deg;
  setup.time_step_fraction = 0.002;
  setup.end_time = 1.0e-3;
  return test::collide(setup);
}

TEST(TsujiDamping, ElasticDurationIsHertzs) {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const auto elastic = plugins::tsujiCollision(0.0);
  EXPECT_NEAR(elastic.duration, 2.0 * std::pow(1.25, 0.4) * 0.4 * beta, 1e-9);
  EXPECT_NEAR(elastic.restitution, 1.0, 1e-9);
}

TEST(HertzCollision, DurationFollowsTheInverseFifthPowerOfTheImpactSpeed) {
  const double m_eff = 0.5 * sphereMass(), r_eff = 0.25 * kDiameter, e_star = effectiveModulus();
  for (const double v : {0.05, 0.5, 3.0}) {
    const test::Collision run = hertzCollision(1.0, v);
    const double expected = 2.8683 * std::pow(m_eff * m_eff / (e_star * e_star * r_eff * v), 0.2);
    EXPECT_NEAR(run.duration, expected, 3e-3 * expected) << "v = " << v;
    EXPECT_NEAR(run.contact_time, expected, 1e-4 * expected) << "v = " << v;  // the time-step query
    EXPECT_NEAR(run.restitution, 1.0, 2e-3) << "v = " << v;
  }
}

TEST(HertzCollision, RestitutionIsTheSameAtEveryImpactSpeed) {
  for (const double e : {0.3, 0.6, 0.9})
    for (const double v : {0.1, 2.0}) {
      const test::Collision run = hertzCollision(e, v);
      EXPECT_NEAR(run.restitution, e, 3e-3 * e) << "e = " << e << ", v = " << v;
    }
}

TEST(HertzCollision, ObliqueImpactOnAWallSpinsAtTheSlidingValue) {
  const double e = 0.9, v = 0.5, angle = 80.0;
  const double v_n = v * std::cos(angle * std::numbers::pi / 180.0);
  const test::Collision run = hertzCollision(e, v, "wall", angle);
  const double expected = 5.0 * 0.4 * (1.0 + e) * v_n / kDiameter;
  EXPECT_NEAR(run.angular_velocity, expected, 0.01 * expected);
  EXPECT_NEAR(run.restitution, e, 3e-3 * e);
}

// A sphere hitting a wall at speed v, `angle` from the normal, integrated with
// tiny explicit steps: the independent reference of the sticking regime.
struct Rebound {
  double tangential_velocity, angular_velocity;
};

Rebound referenceWallRebound(double e, double v, double angle_deg, double friction) {
  const double m = sphereMass(), r = 0.5 * kDiameter, inertia = 0.4 * m * r * r;
  const double e_star = effectiveModulus(), g_star = kYoung / (2.0 * (1.0 + kPoisson)) / (2.0 * (2.0 - kPoisson));
  const double k_n = 4.0 / 3.0 * e_star * std::sqrt(r), k_t = 8.0 * g_star * std::sqrt(r);
  const double damping = plugins::tsujiDampingForRestitution(e) * std::sqrt(m * k_n);
  const double angle = angle_deg * std::numbers::pi / 180.0;
  double delta = 0.0, approach = v * std::cos(angle);  // overlap and its rate
  double v_x = v * std::sin(angle), w_y = 0.0, spring = 0.0;
  const double dt = 2.0e-6 * plugins::tsujiCollision(0.0).duration * std::pow(m / k_n, 0.4) * std::pow(approach, -0.2);
  for (bool started = false; !started || delta > 0.0; started = true) {
    const double root = std::sqrt(delta);
    const double f_n = std::max(0.0, k_n * delta * root + damping * std::sqrt(root) * approach);
    if (started && f_n == 0.0) break;
    const double arm = r - delta;
    spring += (v_x - arm * w_y) * dt;  // the contact point slides by (v - arm w x z) dt
    const double limit = friction * f_n, stiffness = k_t * root;
    if (std::abs(stiffness * spring) > limit) spring = std::copysign(limit / stiffness, spring);
    const double f_x = -stiffness * spring;
    approach -= f_n / m * dt;
    delta += approach * dt;
    v_x += f_x / m * dt;
    w_y += -arm * f_x / inertia * dt;
  }
  return {v_x, std::abs(w_y)};
}

TEST(HertzCollision, StickingImpactMatchesAnIndependentIntegration) {
  const double e = 0.9, v = 0.5, angle = 10.0, friction = 2.0;
  const test::Collision run = hertzCollision(e, v, "wall", angle, friction);
  const Rebound reference = referenceWallRebound(e, v, angle, friction);
  const double v_t = v * std::sin(angle * std::numbers::pi / 180.0);
  // Neither rigid limit: rolling without slip would leave 5/7 v_t, full sliding less.
  EXPECT_GT(std::abs(reference.tangential_velocity - 5.0 / 7.0 * v_t), 0.1 * v_t);
  EXPECT_NEAR(run.tangential_ratio * v_t, reference.tangential_velocity, 0.005 * v_t);
  EXPECT_NEAR(run.angular_velocity, reference.angular_velocity, 0.01 * reference.angular_velocity);
}

}  // namespace
}  // namespace bedload
