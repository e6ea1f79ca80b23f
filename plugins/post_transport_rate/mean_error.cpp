#include "mean_error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace bedload::plugins {

namespace {

constexpr double kWindowFactor = 6.0;
constexpr double kReliableSpan = 20.0;
constexpr double kStoppingSpan = 200.0;

double autocovariance(std::span<const double> centred, std::size_t lag) {
  double sum = 0.0;
  for (std::size_t i = lag; i < centred.size(); ++i) sum += centred[i] * centred[i - lag];
  return sum / static_cast<double>(centred.size());
}

}  // namespace

std::optional<MeanError> meanError(std::span<const double> values) {
  const std::size_t n = values.size();
  if (n < 2) return std::nullopt;
  MeanError result;
  result.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(n);
  std::vector<double> centred(values.begin(), values.end());
  for (double& v : centred) v -= result.mean;
  const double variance = autocovariance(centred, 0);
  if (variance <= 0.0) {
    result.correlation_samples = 0.5;
    result.reliable = true;
    return result;
  }
  double tau = 0.5;
  for (std::size_t window = 1; window < n / 2; ++window) {
    tau += autocovariance(centred, window) / variance;
    if (static_cast<double>(window) >= kWindowFactor * tau) break;
  }
  // A strongly anti-correlated series can drive the sum below zero; its error is then not resolved by the window.
  tau = std::max(tau, 0.5 / static_cast<double>(n));
  result.correlation_samples = tau;
  result.standard_error = std::sqrt(2.0 * tau * variance / static_cast<double>(n));
  result.reliable = static_cast<double>(n) >= kReliableSpan * tau;
  return result;
}

bool TargetErrorRule::reached(std::span<const double> values) {
  if (values.size() < next_test_) return false;
  next_test_ = values.size() + std::max<std::size_t>(1, values.size() / 10);
  const auto error = meanError(values);
  return error && static_cast<double>(values.size()) >= kStoppingSpan * error->correlation_samples &&
         error->mean != 0.0 &&
         error->standard_error <= target_ * std::abs(error->mean);
}

}  // namespace bedload::plugins
