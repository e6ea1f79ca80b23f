// The velocity fluctuation closures against their closed forms.
//  - eddyNormals: 200,000 triples have mean 0, variance 1, fourth moment 3 and
//    no correlation between components, within 5 standard errors; the same
//    (seed, grain, draw) gives the same triple, another seed another one.
//  - yade_random_walk: over 200,000 draws at u* = sqrt(R_xz / rho_f), the
//    moments <u'_x u'_z> = -u*^2, <u'_z^2> = <u'_y^2> = u*^2, <u'_x^2> = 2 u*^2
//    and zero means, within 5 standard errors (uncorrelated components,
//    u'_x = r3 u*, would give <u'_x u'_z> = 0 and fail; so would a u* off by 1 %
//    in <u'_z^2>); the lifetime 0.33 kappa (z - z_bed) / u* above the viscous
//    sublayer, 0.33 kappa 11.6 nu / u*^2 within it, and the 10 s cap, to 1e-12;
//    no eddy at or below the bed, above the free surface or without shear; and
//    `none` gives none anywhere.
#include <gtest/gtest.h>

#include <cmath>

#include "fluctuation_random_walk/random_walk.hpp"

namespace bedload {
namespace {

constexpr int kDraws = 200000;
constexpr double kRhoF = 1000.0, kNu = 1.0e-6;
const FluidProperties kWater{kRhoF, kNu};

plugins::YadeRandomWalk randomWalk() {
  ParamSet params;
  params.set("bed_elevation", 0.0);
  params.set("max_lifetime", 10.0);
  return plugins::YadeRandomWalk(params);
}

TEST(EddyNormals, StandardNormalIndependentAndReproducible) {
  double mean[3] = {0, 0, 0}, square[3] = {0, 0, 0}, fourth = 0.0, cross_12 = 0.0, cross_13 = 0.0, cross_23 = 0.0;
  for (int n = 0; n < kDraws; ++n) {
    const auto r = eddyNormals(11, n % 1000, n / 1000);
    for (int k = 0; k < 3; ++k) mean[k] += r[k] / kDraws, square[k] += r[k] * r[k] / kDraws;
    fourth += std::pow(r[0], 4) / kDraws;
    cross_12 += r[0] * r[1] / kDraws, cross_13 += r[0] * r[2] / kDraws, cross_23 += r[1] * r[2] / kDraws;
  }
  const double error = 1.0 / std::sqrt(static_cast<double>(kDraws));  // of a mean of unit variance
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(mean[k], 0.0, 5 * error) << k;
    EXPECT_NEAR(square[k], 1.0, 5 * std::sqrt(2.0) * error) << k;
  }
  EXPECT_NEAR(fourth, 3.0, 5 * std::sqrt(96.0) * error);
  for (const double cross : {cross_12, cross_13, cross_23}) EXPECT_NEAR(cross, 0.0, 5 * error);
  EXPECT_EQ(eddyNormals(3, 42, 7), eddyNormals(3, 42, 7));
  EXPECT_NE(eddyNormals(3, 42, 7), eddyNormals(4, 42, 7));
  EXPECT_NE(eddyNormals(3, 42, 7), eddyNormals(3, 43, 7));
  EXPECT_NE(eddyNormals(3, 42, 7), eddyNormals(3, 42, 8));
}

TEST(YadeRandomWalk, MomentsReproduceTheReynoldsStress) {
  const auto model = randomWalk();
  const VelocityFluctuation::Site site{0.01, 0.05, 1.0};  // R_xz = 1 Pa: u* = 0.0316 m/s
  const double friction_velocity_2 = site.reynolds_stress / kRhoF;
  ASSERT_TRUE(model.inFlow(site));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), square = Eigen::Vector3d::Zero();
  double cross_xz = 0.0;
  for (int n = 0; n < kDraws; ++n) {
    const Eigen::Vector3d u = model.draw(site, kWater, eddyNormals(5, n, 0)).velocity;
    mean += u / kDraws;
    square += u.cwiseProduct(u) / kDraws;
    cross_xz += u.x() * u.z() / kDraws;
  }
  const double error = 1.0 / std::sqrt(static_cast<double>(kDraws));
  const double u_star = std::sqrt(friction_velocity_2);
  EXPECT_NEAR(mean.x(), 0.0, 5 * std::sqrt(2.0) * error * u_star);
  EXPECT_NEAR(mean.y(), 0.0, 5 * error * u_star);
  EXPECT_NEAR(mean.z(), 0.0, 5 * error * u_star);
  EXPECT_NEAR(cross_xz / friction_velocity_2, -1.0, 5 * std::sqrt(3.0) * error);  // var((r3 - r1) r1) = 3
  EXPECT_NEAR(square.z() / friction_velocity_2, 1.0, 5 * std::sqrt(2.0) * error);
  EXPECT_NEAR(square.y() / friction_velocity_2, 1.0, 5 * std::sqrt(2.0) * error);
  EXPECT_NEAR(square.x() / friction_velocity_2, 2.0, 5 * std::sqrt(8.0) * error);  // r3 - r1 ~ N(0, 2)
}

TEST(YadeRandomWalk, LifetimeIsTheEddyTurnoverTime) {
  const auto model = randomWalk();
  const std::array<double, 3> normals = {0.3, -1.2, 0.7};
  const double turnover = plugins::YadeRandomWalk::kTurnover * plugins::YadeRandomWalk::kKarman;
  const double u_star = std::sqrt(1.0 / kRhoF);
  // Above the viscous sublayer (11.6 nu / u* = 0.37 mm): the eddy is kappa z big.
  EXPECT_NEAR(model.draw({0.01, 0.05, 1.0}, kWater, normals).lifetime, turnover * 0.01 / u_star, 1e-12);
  // Within it: the sublayer's size.
  const double sublayer = 11.6 * kNu / u_star;
  ASSERT_GT(sublayer, 1e-5);
  EXPECT_NEAR(model.draw({1e-5, 0.05, 1.0}, kWater, normals).lifetime, turnover * sublayer / u_star, 1e-12);
  // Nearly no shear: the cap.
  EXPECT_DOUBLE_EQ(model.draw({0.01, 0.05, 1e-8}, kWater, normals).lifetime, 10.0);
  const Eigen::Vector3d u = model.draw({0.01, 0.05, 1.0}, kWater, normals).velocity;
  EXPECT_NEAR(u.x(), (0.7 - 0.3) * u_star, 1e-15);
  EXPECT_NEAR(u.y(), -1.2 * u_star, 1e-15);
  EXPECT_NEAR(u.z(), 0.3 * u_star, 1e-15);
}

TEST(YadeRandomWalk, NoEddyInTheBedAboveTheSurfaceOrWithoutShear) {
  const auto model = randomWalk();
  EXPECT_FALSE(model.inFlow({0.0, 0.05, 1.0}));    // at the bed elevation
  EXPECT_FALSE(model.inFlow({-0.01, 0.05, 1.0}));  // in the bed
  EXPECT_FALSE(model.inFlow({0.06, 0.05, 1.0}));   // above the free surface
  EXPECT_FALSE(model.inFlow({0.01, 0.05, 0.0}));   // no shear
  const plugins::NoFluctuation none{ParamSet()};
  EXPECT_FALSE(none.inFlow({0.01, 0.05, 1.0}));
  EXPECT_FALSE(none.fluctuates());
  EXPECT_TRUE(model.fluctuates());
}

}  // namespace
}  // namespace bedload
