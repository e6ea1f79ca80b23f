// transport_rate (post_processor): the bedload transport rate from the slice
// profiles of `volume_slices`, at each of its samples,
//     Q_s = sum_c integral q_s,c dz = sum_c sum_k q_s,c,k h   (m^2/s),
//     Q_s* = Q_s / sqrt((rho_p / rho_f - 1) g d_l^3),
// as a series (t, qs, qs_star) and, over the averaging window, its time mean
// with the standard error of a correlated mean (mean_error.hpp: the series'
// integrated correlation time, Sokal's automatic window) and that time.
// Schedule it right after the averager, at the same interval. With the DEM's
// series connected (`dem_series`), each row also carries the DEM's latest
// kinetic energy and largest overlap, so /series/ holds the run's one record.
// Steady state: the series (spin-up included) in batch means of
// `transient_batch` samples gives the transient's end by MSER (transient.hpp),
// `transient_end` in the summary. When the average starts before it, the
// summary gives the transient's bias of the mean (against the mean of the
// steady part, `transient_bias_qs_star`), and the run warns (log and the
// summary's `warnings`) when that exceeds twice the steady part's standard error.
// Averaging window: from `average_start`, or, with `start_after_transient`,
// from the first sample after the series so far is steady (MSER's truncation
// short of half the series, over 50 batch means at least), not before
// `transient_floor` and at `average_start` at the latest (then with a
// warning); this node then holds and opens every average of the run
// (RunContext::averagesOpen), the start is the summary's `average_start`, and
// the run ends once the averages span `average_time` (when > 0). With
// `target_error` > 0 the run ends at the first test (mean_error.hpp) where the
// relative standard error of the mean is at most the target, or at the end time.
#pragma once

#include <memory>
#include <optional>

#include "bedload/core/registry.hpp"
#include "bedload/data/profiles.hpp"
#include "bedload/data/time_series.hpp"
#include "mean_error.hpp"

namespace bedload::plugins {

class TransportRate : public Node {
 public:
  static constexpr Kind kind = Kind::PostProcessor;
  static constexpr const char* type_name = "transport_rate";
  static ParamDecl validParams();
  static Ports ports();
  explicit TransportRate(const ParamSet& params);

  void initialize(RunContext& context) override;
  void connected() override;
  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;

 private:
  void addToAverage(RunContext& context, double rate);
  void addToBatch(double time, double rate);
  void openAveragesAtSteadyState(RunContext& context);
  void checkSteadyState(RunContext& context, double mean) const;

  double scale_, average_start_, transient_floor_, average_time_;
  bool start_after_transient_;
  std::int64_t transient_batch_;
  std::optional<TargetErrorRule> target_rule_;
  std::optional<double> averages_opened_after_;  // with start_after_transient, once open
  std::vector<double> averaged_;  // Q_s of the samples in the average
  std::vector<double> batch_means_, batch_start_times_;  // of the whole series, for the transient
  double batch_sum_ = 0.0;
  std::int64_t batch_count_ = 0;
  std::shared_ptr<TimeSeries> series_;
  const TimeSeries* dem_series_ = nullptr;
};

void registerTransportRate(Registrar& registrar);

}  // namespace bedload::plugins
