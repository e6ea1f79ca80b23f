// The error of a correlated mean and the target-error stopping rule, on
// series whose mean and correlation are known: AR(1), x_i = rho x_{i-1} +
// sqrt(1 - rho^2) e_i, whose integrated correlation time is
// (1 + rho) / (2 (1 - rho)) samples (rho = 0.9: 9.5).
//   - meanError recovers tau within 15 % on 2e5 samples, and its error is the
//     spread of the means of 200 independent series within 10 % (the error
//     of white noise, tau = 1/2, would be 4.4 times too small and fails).
//   - The stopping rule, on 300 series of Q = 1 + 0.1 x and of the lognormal
//     Q = exp(0.1 x - 0.005) (whose noise grows with its level, so a relative
//     target could favour low or high means), stops with an unbiased mean
//     (within 3 standard errors of the 300 stopped means, and under a tenth of
//     the target) and with its reported error the actual one: the RMS
//     deviation of the stopped means from 1 within 15 % of the target (1.08
//     and 0.92 times it). A rule that may stop from 100 correlation times on
//     (1.24 and 1.17 times), or one without the correlation, fails.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "post_transport_rate/mean_error.hpp"

namespace bedload {
namespace {

std::vector<double> autoregressive(std::size_t n, double rho, std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  std::vector<double> x(n);
  x[0] = normal(random);
  for (std::size_t i = 1; i < n; ++i) x[i] = rho * x[i - 1] + std::sqrt(1.0 - rho * rho) * normal(random);
  return x;
}

constexpr double kRho = 0.9;
const double kTau = (1.0 + kRho) / (2.0 * (1.0 - kRho));

TEST(MeanError, RecoversTheCorrelationTime) {
  std::mt19937_64 random(7);
  const auto error = plugins::meanError(autoregressive(200000, kRho, random));
  ASSERT_TRUE(error);
  EXPECT_NEAR(error->correlation_samples, kTau, 0.15 * kTau);
  EXPECT_TRUE(error->reliable);
}

TEST(MeanError, IsTheSpreadOfIndependentMeans) {
  std::mt19937_64 random(11);
  double squares = 0.0, reported = 0.0;
  const int series = 200;
  for (int s = 0; s < series; ++s) {
    const auto error = plugins::meanError(autoregressive(4000, kRho, random));
    squares += error->mean * error->mean;
    reported += error->standard_error;
  }
  EXPECT_NEAR(reported / series, std::sqrt(squares / series), 0.1 * std::sqrt(squares / series));
}

TEST(MeanError, ShortSeriesIsNotReliable) {
  std::mt19937_64 random(3);
  EXPECT_FALSE(plugins::meanError(autoregressive(200, 0.99, random))->reliable);
  EXPECT_FALSE(plugins::meanError(std::vector<double>{1.0}));
}

struct Stopped {
  double bias, bias_error, rms_deviation;
};

Stopped stopAtTarget(double target, bool lognormal) {
  std::mt19937_64 random(lognormal ? 21 : 17);
  const int series = 300;
  double sum = 0.0, squares = 0.0;
  for (int s = 0; s < series; ++s) {
    std::vector<double> q = autoregressive(40000, kRho, random);
    for (double& v : q) v = lognormal ? std::exp(0.1 * v - 0.005) : 1.0 + 0.1 * v;
    plugins::TargetErrorRule rule(target);
    std::size_t n = 2;
    for (; n < q.size(); ++n)
      if (rule.reached(std::span(q).first(n))) break;
    const double deviation = plugins::meanError(std::span(q).first(n))->mean - 1.0;
    sum += deviation;
    squares += deviation * deviation;
  }
  const double bias = sum / series, rms = std::sqrt(squares / series);
  return {bias, rms / std::sqrt(series), rms};
}

TEST(TargetError, StopsUnbiasedAtTheErrorReported) {
  const double target = 0.01;
  for (const bool lognormal : {false, true}) {
    const Stopped stopped = stopAtTarget(target, lognormal);
    EXPECT_LT(std::abs(stopped.bias), 3.0 * stopped.bias_error) << (lognormal ? "lognormal" : "normal");
    EXPECT_LT(std::abs(stopped.bias), 0.1 * target);
    EXPECT_NEAR(stopped.rms_deviation, target, 0.15 * target) << (lognormal ? "lognormal" : "normal");
  }
}

TEST(TargetError, TestsOnlyAtGrowingLengths) {
  plugins::TargetErrorRule rule(0.5);
  std::vector<double> q(200, 1.0);
  EXPECT_FALSE(rule.reached(std::span(q).first(99)));
  EXPECT_TRUE(rule.reached(std::span(q).first(100)));
  EXPECT_EQ(rule.nextTest(), 110u);
  EXPECT_FALSE(rule.reached(std::span(q).first(109)));
}

}  // namespace
}  // namespace bedload
