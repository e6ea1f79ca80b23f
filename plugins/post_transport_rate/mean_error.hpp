// The standard error of the mean of a stationary, correlated series, and the
// sequential rule that ends an average once it reaches a target error.
//
// Error (Sokal's automatic window; Sokal 1997, "Monte Carlo methods in
// statistical mechanics", sec. 3): with C_k the autocovariance at lag k of the
// N values (mean removed, normalised by N) and rho_k = C_k / C_0, the
// integrated autocorrelation time
//     tau(W) = 1/2 + sum_{k = 1..W} rho_k      (in samples)
// is read at the smallest window W >= c tau(W), c = 6, which keeps the bias
// of the truncated sum below e^-6 for an exponential correlation while the
// noise of the sum stays small; then
//     s_mean^2 = 2 tau C_0 / N.
// The estimate is `reliable` when the series spans 20 tau or more (shorter
// series underestimate tau, and the error with it).
//
// Stopping rule: the average is tested at lengths growing by 10 % (N_1 = 100
// samples, N_{j+1} = N_j + floor(N_j / 10)) and ends at the first test where it
// spans 200 tau or more and s_mean / |mean| <= target. An average stops
// preferentially where its error is underestimated, and tau is underestimated
// most on short series: on AR(1) series at a 1 % target the RMS error of the
// stopped means exceeds the target by 20-40 % when tests start at 20 or 100
// tau, and is within 10 % of it from 200 tau; sparse tests keep the bias of
// the mean well below the error. tests/plugins/post_transport_rate/
// test_mean_error.cpp measures both on series whose mean is known.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace bedload::plugins {

struct MeanError {
  double mean = 0.0;
  double standard_error = 0.0;
  double correlation_samples = 0.0;  // tau, in samples
  bool reliable = false;             // N >= 20 tau
};

// None for fewer than 2 values.
std::optional<MeanError> meanError(std::span<const double> values);

class TargetErrorRule {
 public:
  explicit TargetErrorRule(double target_relative_error) : target_(target_relative_error) {}
  // Whether the average of `values` (all the samples so far) has reached the
  // target; it is evaluated only when values.size() reaches the next test length.
  bool reached(std::span<const double> values);
  std::size_t nextTest() const { return next_test_; }
  void setNextTest(std::size_t samples) { next_test_ = samples; }

 private:
  double target_;
  std::size_t next_test_ = 100;
};

}  // namespace bedload::plugins
