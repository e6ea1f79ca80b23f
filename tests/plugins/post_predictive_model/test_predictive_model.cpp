// The paper's predictive model (plugins/post_predictive_model): against an
// independent fine double trapezoid, the paper's own number, and the model's
// limits (r = 1, interface below z_1, interface above z_2), convergence in the
// quadrature tolerance, and monotonicity in theta and N_l; Delta Q from DEM
// profiles on synthetic profiles with a closed-form answer.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "post_predictive_model/additional_transport.hpp"
#include "post_predictive_model/mobility_model.hpp"
#include "post_predictive_model/quadrature.hpp"

namespace bedload::plugins {
namespace {

MobilityScene scene(double theta, double layers) {
  MobilityScene s;
  s.theta = theta;
  s.n_large_layers = layers;
  return s;
}

// Delta Q by trapezoids: v_m cumulated from v_m' on n intervals, then integrated again.
double trapezoidDeltaQ(const MobilityScene& s, const MobilityRheology& law, std::size_t n) {
  const MobilityModel model(s, law);
  const double z_1 = model.depthOfFriction(law.mu_1), z_i = -s.n_large_layers * s.d_large, h = (z_i - z_1) / static_cast<double>(n);
  double velocity = 0.0, area = 0.0, previous_gradient = model.velocityGradient(z_1);
  for (std::size_t k = 1; k <= n; ++k) {
    const double gradient = model.velocityGradient(z_1 + h * static_cast<double>(k));
    const double next = velocity + 0.5 * h * (previous_gradient + gradient);
    area += 0.5 * h * (velocity + next);
    velocity = next;
    previous_gradient = gradient;
  }
  const double excess = s.d_large / s.d_small - 1.0;
  return excess * law.phi_max * (area + s.n_large_layers * s.d_large * velocity);
}

TEST(Quadrature, AdaptiveGaussKronrodMeetsItsTolerance) {
  // sqrt(x) has an unbounded derivative at 0: the adaptive rule must refine there.
  const auto result = integrateAdaptive([](double x) { return std::sqrt(x); }, 0.0, 1.0, 1e-10);
  EXPECT_NEAR(result.value, 2.0 / 3.0, 1e-10);
  EXPECT_NEAR(integrateAdaptive([](double x) { return std::cos(x); }, 0.0, 2.0, 1e-12).value, std::sin(2.0), 1e-12);
}

TEST(PredictiveModel, PapersSlipAtTheta045TwoLayers) {
  // With the integral from z_1 (the paper prints "from 0", see the plugin README) Delta v = 0.371 sqrt(g d_l).
  const MobilityPrediction p = MobilityModel(scene(0.45, 2.0), {}).predict(1e-10);
  ASSERT_TRUE(p.applicable) << p.reason;
  EXPECT_NEAR(p.delta_v_over_sqrt_g_dl, 0.371, 5e-4);
  EXPECT_NEAR(p.z_i, -0.012, 1e-15);
  EXPECT_NEAR(p.delta_q, p.delta_q1 + p.delta_q2, 1e-18);
}

TEST(PredictiveModel, MatchesAFineDoubleTrapezoid) {
  for (const auto& [theta, layers] : {std::pair{0.45, 2.0}, {0.3, 1.0}, {0.8, 3.0}}) {
    const MobilityScene s = scene(theta, layers);
    const MobilityPrediction p = MobilityModel(s, {}).predict(1e-12);
    ASSERT_TRUE(p.applicable && p.delta_q > 0.0) << theta << " " << layers << ": " << p.reason;
    EXPECT_NEAR(p.delta_q / trapezoidDeltaQ(s, {}, 400000), 1.0, 1e-6) << "theta " << theta << ", N_l " << layers;
  }
}

TEST(PredictiveModel, ConvergesAsTheToleranceTightens) {
  const double reference = MobilityModel(scene(0.45, 2.0), {}).predict(1e-14).delta_q;
  double previous = INFINITY;
  for (const double tolerance : {1e-3, 1e-6, 1e-9}) {
    const double error = std::abs(MobilityModel(scene(0.45, 2.0), {}).predict(tolerance).delta_q / reference - 1.0);
    EXPECT_LE(error, 10.0 * tolerance) << tolerance;
    EXPECT_LE(error, previous);
    previous = error;
  }
}

TEST(PredictiveModel, VanishesForEqualSizes) {
  MobilityScene s = scene(0.45, 2.0);
  s.d_small = s.d_large;
  const MobilityPrediction p = MobilityModel(s, {}).predict(1e-10);
  EXPECT_TRUE(p.applicable);
  EXPECT_EQ(p.delta_q, 0.0);
  EXPECT_EQ(p.delta_v, 0.0);
}

TEST(PredictiveModel, NothingWhenTheInterfaceLiesBelowTheCreepingDepth) {
  const MobilityPrediction p = MobilityModel(scene(0.2, 4.0), {}).predict(1e-10);
  EXPECT_LT(p.z_i, p.z_1);
  EXPECT_TRUE(p.applicable);
  EXPECT_EQ(p.delta_q, 0.0);
  EXPECT_NE(p.reason.find("below z_1"), std::string::npos) << p.reason;
}

TEST(PredictiveModel, RefusesAnInterfaceWhereMuExceedsMu2) {
  const MobilityPrediction p = MobilityModel(scene(0.45, 0.5), {}).predict(1e-10);
  EXPECT_FALSE(p.applicable);
  EXPECT_GE(p.mu_at_interface, 0.97);
  EXPECT_NE(p.reason.find(">= mu_2"), std::string::npos) << p.reason;
}

TEST(PredictiveModel, GrowsWithThetaAndFallsWithLayers) {
  const std::vector<double> thetas = {0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
  for (std::size_t k = 1; k < thetas.size(); ++k)
    EXPECT_GT(MobilityModel(scene(thetas[k], 3.0), {}).predict(1e-10).delta_q,
              MobilityModel(scene(thetas[k - 1], 3.0), {}).predict(1e-10).delta_q)
        << thetas[k];
  double previous = INFINITY;
  for (const double layers : {1.0, 2.0, 3.0, 4.0}) {
    const double delta_q = MobilityModel(scene(0.45, layers), {}).predict(1e-10).delta_q;
    EXPECT_LT(delta_q, previous) << layers;
    previous = delta_q;
  }
}

// Step concentration phi_0 below z = 0, linear velocity a (z - z_0) above z_0 = -5 mm, and a
// mixture that slips by dv above z_i = -2 mm (on slices of 0.1 mm, edges at z_0, z_i and 0):
//   Delta v = dv,  Delta Q1 = (r - 1) phi_0 a (z_i - z_0)^2 / 2,  Delta Q2 = dv phi_0 (0 - z_i).
TEST(AdditionalTransport, ClosedFormOnSyntheticProfiles) {
  const double phi_0 = 0.6, a = 40.0, z_0 = -5e-3, z_i = -2e-3, dv = 0.03, ratio = 2.0, h = 1e-4;
  TransportProfiles reference, mixture;
  for (int k = 0; k < 200; ++k) {
    const double z = -0.01 + (k + 0.5) * h;
    const double velocity = z > z_0 ? a * (z - z_0) : 0.0;
    reference.z.push_back(z);
    reference.phi.push_back(z < 0.0 ? phi_0 : 0.0);
    reference.vx.push_back(velocity);
    mixture.z.push_back(z);
    mixture.phi.push_back(reference.phi.back());
    mixture.vx.push_back(z > z_i ? velocity + dv : 0.5 * velocity);  // below z_i: anything
  }
  const ProfileTransport result = additionalTransportFromProfiles(reference, mixture, z_i, ratio);
  EXPECT_NEAR(result.delta_v, dv, 1e-14);
  EXPECT_NEAR(result.delta_q1, (ratio - 1.0) * phi_0 * a * (z_i - z_0) * (z_i - z_0) / 2.0, 1e-15);
  EXPECT_NEAR(result.delta_q2, dv * phi_0 * (0.0 - z_i), 1e-15);
  EXPECT_NEAR(result.delta_q, result.delta_q1 + result.delta_q2, 1e-18);
}

TEST(AdditionalTransport, SliceIntegralCountsTheStraddlingSliceByItsShare) {
  const std::vector<double> z = {0.5, 1.5, 2.5}, values = {1.0, 10.0, 100.0};
  EXPECT_DOUBLE_EQ(sliceIntegral(z, values, 1.25, 2.5), 0.75 * 10.0 + 0.5 * 100.0);
  EXPECT_DOUBLE_EQ(sliceIntegral(z, values, -1e300, 1e300), 111.0);
}

}  // namespace
}  // namespace bedload::plugins
