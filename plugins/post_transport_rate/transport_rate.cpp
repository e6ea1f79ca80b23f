#include "transport_rate.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <span>

#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"
#include "mean_error.hpp"
#include "transient.hpp"

namespace bedload::plugins {

ParamDecl TransportRate::validParams() {
  ParamDecl decl("Transport rate Q_s and Q_s* from slice profiles, with the error of a correlated mean");
  decl.addDouble("d_large", "diameter of the Shields and Q_s* scaling d_l").unit("m").defaultValue(6.0e-3)
      .greaterThan(0.0);
  decl.addDouble("density_ratio", "rho_p / rho_f").unit("1").defaultValue(2.5).greaterThan(1.0)
      .sceneConstant("density_ratio");
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).greaterThan(0.0)
      .sceneConstant("gravity");
  decl.addDouble("average_start", "samples from this time on enter the mean (with start_after_transient: the latest "
                 "start)").unit("s").defaultValue(0.0).atLeast(0.0);
  decl.addBool("start_after_transient", "the run's averages start once Q_s*'s transient has ended (MSER on the series "
               "so far), not before transient_floor, at average_start at the latest").defaultValue(false);
  decl.addDouble("transient_floor", "earliest start of the averages with start_after_transient").unit("s")
      .defaultValue(5.0).atLeast(0.0);
  decl.addDouble("average_time", "with start_after_transient, the run ends once the averages span this long (0: at "
                 "the end time)").unit("s").defaultValue(0.0).atLeast(0.0);
  decl.addDouble("target_error", "relative standard error of the mean Q_s* at which the run ends (0: run to the "
                 "end time)").unit("1").defaultValue(0.0).atLeast(0.0).lessThan(1.0);
  decl.addInt("transient_batch", "samples per batch mean of the transient's detection (MSER-m)").unit("1")
      .defaultValue(5).atLeast(1);
  return decl;
}

Ports TransportRate::ports() {
  return Ports()
      .input<Profiles>("profiles", "slice profiles with qs_<class> columns (volume_slices)")
      .optionalInput<TimeSeries>("dem_series", "the DEM's series: its latest kinetic energy, overlap, ... join each row")
      .output<TimeSeries>("series", "t, qs, qs_star (and the DEM's columns but t)");
}

TransportRate::TransportRate(const ParamSet& params)
    : scale_(1.0 / std::sqrt((params.getDouble("density_ratio") - 1.0) * params.getDouble("gravity") *
                             std::pow(params.getDouble("d_large"), 3))),
      average_start_(params.getDouble("average_start")),
      transient_floor_(params.getDouble("transient_floor")),
      average_time_(params.getDouble("average_time")),
      start_after_transient_(params.getBool("start_after_transient")),
      transient_batch_(params.getInt("transient_batch")) {
  if (const double target = params.getDouble("target_error"); target > 0.0) target_rule_.emplace(target);
  series_ = provide<TimeSeries>("series");
  series_->addColumn("t", "s");
  series_->addColumn("qs", "m^2/s");
  series_->addColumn("qs_star", "1");
}

void TransportRate::initialize(RunContext& context) {
  if (start_after_transient_) context.holdAverages();
}

void TransportRate::connected() {
  if (!hasInput("dem_series")) return;
  dem_series_ = &input<TimeSeries>("dem_series");
  for (const auto& column : dem_series_->columns())
    if (column.name != "t") series_->addColumn(column.name, column.unit);
}

void TransportRate::execute(RunContext& context) {
  const Profiles& profiles = input<Profiles>("profiles");
  double rate = 0.0;
  for (const auto& column : profiles.columns())
    if (column.name.rfind("qs_", 0) == 0)
      for (std::size_t k = 0; k < column.values.size(); ++k) rate += column.values[k] * profiles.grid.height(k);
  std::vector<double> row{context.time(), rate, rate * scale_};
  if (dem_series_)
    for (const auto& column : dem_series_->columns())
      if (column.name != "t") row.push_back(column.values.empty() ? 0.0 : column.values.back());
  series_->appendRow(row);
  if (context.averagesOpen(context.time(), average_start_)) addToAverage(context, rate);
  addToBatch(context.time(), rate);
  if (start_after_transient_ && !averages_opened_after_) openAveragesAtSteadyState(context);
}

void TransportRate::addToAverage(RunContext& context, double rate) {
  averaged_.push_back(rate);
  if (averages_opened_after_ && average_time_ > 0.0 &&
      context.time() + 1e-12 >= *averages_opened_after_ + average_time_)
    context.requestEnd(fmt::format("the averages span average_time = {:.4g} s from their start at t = {:.4g} s",
                                   average_time_, *averages_opened_after_));
  if (!target_rule_ || !target_rule_->reached(averaged_)) return;
  const auto error = meanError(averaged_);
  context.requestEnd(fmt::format("the mean Q_s* reached the target error: {:.3g} % over {} samples",
                                 100.0 * error->standard_error / std::abs(error->mean), averaged_.size()));
}

// The averages open after this sample once the series so far has a steady part longer than its transient (MSER's
// truncation short of its largest, half the series, over 50 batch means at least), not before transient_floor; at
// average_start they open whatever the series, with a warning.
void TransportRate::openAveragesAtSteadyState(RunContext& context) {
  const double time = context.time();
  if (time + 1e-12 < transient_floor_) return;
  const bool steady = batch_means_.size() >= 50 && mserTruncation(batch_means_) < batch_means_.size() / 2;
  if (!steady && time + 1e-12 < average_start_) return;
  averages_opened_after_ = time;
  context.openAveragesAfter(time);
  context.summary()["average_start"] = time;
  if (steady) {
    log().info("Q_s* steady at t = {:.4g} s: the averages start", time);
    return;
  }
  const std::string warning = fmt::format(
      "Q_s* is still not steady at t = {:.3g} s, the latest start of the averages (average_start): they start there; "
      "raise spinup_time", time);
  log().warn("{}", warning);
  context.summary()["warnings"].push_back(warning);
}

void TransportRate::addToBatch(double time, double rate) {
  if (batch_count_ == 0) batch_start_times_.push_back(time);
  batch_sum_ += rate;
  if (++batch_count_ < transient_batch_) return;
  batch_means_.push_back(batch_sum_ / static_cast<double>(batch_count_));
  batch_sum_ = 0.0;
  batch_count_ = 0;
}

namespace {

double meanOf(std::span<const double> values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

}  // namespace

// The transient's end from the whole series (spin-up included); when the average starts before it, the bias
// the transient gives the mean against the steady part's mean, and a warning when that exceeds twice the
// steady part's standard error.
void TransportRate::checkSteadyState(RunContext& context, double mean) const {
  if (batch_means_.size() < 4) return;
  const std::size_t truncation = mserTruncation(batch_means_);
  const double end = batch_start_times_[truncation];
  auto& summary = context.summary();
  summary["transient_end"] = end;
  if (truncation == batch_means_.size() / 2)
    summary["transient_end_note"] = "the series drifts up to its half at least: the transient may be longer";
  const double start = averages_opened_after_.value_or(average_start_);
  if (start + 1e-12 >= end) return;
  const std::span<const double> steady = std::span(batch_means_).subspan(truncation);
  const double bias = mean - meanOf(steady);
  summary["transient_bias_qs_star"] = bias * scale_;
  const auto steady_error = meanError(steady);
  const double noise = steady_error ? steady_error->standard_error : 0.0;
  if (std::abs(bias) <= 2.0 * noise) return;
  const std::string warning = fmt::format(
      "Q_s* is not stationary before t = {:.3g} s (MSER on means of {} samples), but the average starts at {:.3g} s: "
      "the transient shifts the mean Q_s* by {:+.3g} ({:.1f} standard errors of the steady part); lengthen the "
      "spin-up (spinup_time) to at least {:.3g} s",
      end, transient_batch_, start, bias * scale_, noise > 0.0 ? std::abs(bias) / noise : INFINITY, end);
  log().warn("{}", warning);
  summary["warnings"].push_back(warning);
}

void TransportRate::finalize(RunContext& context) {
  if (averaged_.empty()) {
    const std::string warning = fmt::format(
        "no sample of Q_s* entered the average: the run ended at t = {:.4g} s, before the averages {} (average_start "
        "= {:.4g} s); give it an average_time > 0", context.time(),
        context.averagesHeld() ? "opened" : "started", average_start_);
    log().warn("{}", warning);
    context.summary()["warnings"].push_back(warning);
    return;
  }
  const double mean = meanOf(averaged_);
  auto& summary = context.summary();
  summary["qs"] = mean;
  summary["qs_star"] = mean * scale_;
  if (const auto error = meanError(averaged_)) {
    summary["qs_star_stderr"] = error->standard_error * scale_;
    const std::vector<double>& times = series_->columns().front().values;  // t, one row per sample
    const double interval = times.size() >= 2 ? times.back() - times[times.size() - 2] : 0.0;
    summary["qs_star_correlation_time"] = error->correlation_samples * interval;
    if (!error->reliable)
      summary["qs_star_stderr_note"] = "the average spans fewer than 20 correlation times: its error is underestimated";
  }
  checkSteadyState(context, mean);
}

void TransportRate::saveState(const StateWriter& out) const {
  out.put("averaged", averaged_);
  out.put("batch_means", batch_means_);
  out.put("batch_start_times", batch_start_times_);
  out.put("open_batch", std::vector<double>{batch_sum_, static_cast<double>(batch_count_)});
  out.put("averaging", std::vector<double>{averages_opened_after_.value_or(-1.0),
                                           target_rule_ ? static_cast<double>(target_rule_->nextTest()) : 0.0});
}

void TransportRate::restoreState(const StateReader& in, RunContext& context) {
  in.get("averaged", averaged_);
  in.get("batch_means", batch_means_);
  in.get("batch_start_times", batch_start_times_);
  std::vector<double> open_batch;
  in.get("open_batch", open_batch);
  batch_sum_ = open_batch.at(0);
  batch_count_ = static_cast<std::int64_t>(open_batch.at(1));
  std::vector<double> averaging;
  in.get("averaging", averaging);
  if (averaging.size() != 2) throw std::runtime_error("transport_rate: the checkpoint's averaging state is damaged");
  if (averaging[0] >= 0.0) {
    averages_opened_after_ = averaging[0];
    context.openAveragesAfter(averaging[0]);
  }
  if (target_rule_) target_rule_->setNextTest(static_cast<std::size_t>(averaging[1]));
}

void registerTransportRate(Registrar& registrar) { registerType<TransportRate>(registrar); }

}  // namespace bedload::plugins
