#include "transport_rate.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <span>

#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"
#include "transient.hpp"

namespace bedload::plugins {

ParamDecl TransportRate::validParams() {
  ParamDecl decl("Transport rate Q_s and Q_s* from slice profiles, with its block-averaged error");
  decl.addDouble("d_large", "diameter of the Shields and Q_s* scaling d_l").unit("m").defaultValue(6.0e-3)
      .greaterThan(0.0);
  decl.addDouble("density_ratio", "rho_p / rho_f").unit("1").defaultValue(2.5).greaterThan(1.0)
      .sceneConstant("density_ratio");
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).greaterThan(0.0)
      .sceneConstant("gravity");
  decl.addDouble("average_start", "samples from this time on enter the mean").unit("s").defaultValue(0.0).atLeast(0.0);
  decl.addInt("blocks", "blocks of the error estimate").unit("1").defaultValue(10).atLeast(2);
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
      blocks_(params.getInt("blocks")),
      transient_batch_(params.getInt("transient_batch")) {
  series_ = provide<TimeSeries>("series");
  series_->addColumn("t", "s");
  series_->addColumn("qs", "m^2/s");
  series_->addColumn("qs_star", "1");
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
  if (context.time() + 1e-12 >= average_start_) averaged_.push_back(rate);
  addToBatch(context.time(), rate);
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

// Standard error of the mean of `values` from `blocks` consecutive block means (none if a block would be empty).
std::optional<double> blockStandardError(std::span<const double> values, std::size_t blocks) {
  const std::size_t per_block = values.size() / blocks;
  if (per_block == 0 || blocks < 2) return std::nullopt;
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const double block = std::accumulate(values.begin() + static_cast<std::ptrdiff_t>(b * per_block),
                                         values.begin() + static_cast<std::ptrdiff_t>((b + 1) * per_block), 0.0) /
                         static_cast<double>(per_block);
    sum += block;
    sum_squares += block * block;
  }
  const double m = static_cast<double>(blocks), block_mean = sum / m;
  const double variance = std::max(0.0, (sum_squares / m - block_mean * block_mean) * m / (m - 1.0));
  return std::sqrt(variance / m);
}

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
  if (average_start_ + 1e-12 >= end) return;
  const std::span<const double> steady = std::span(batch_means_).subspan(truncation);
  const double bias = mean - meanOf(steady);
  summary["transient_bias_qs_star"] = bias * scale_;
  const double noise = blockStandardError(steady, std::min<std::size_t>(10, steady.size())).value_or(0.0);
  if (std::abs(bias) <= 2.0 * noise) return;
  const std::string warning = fmt::format(
      "Q_s* is not stationary before t = {:.3g} s (MSER on means of {} samples), but the average starts at {:.3g} s: "
      "the transient shifts the mean Q_s* by {:+.3g} ({:.1f} standard errors of the steady part); lengthen the "
      "spin-up (spinup_time) to at least {:.3g} s",
      end, transient_batch_, average_start_, bias * scale_, noise > 0.0 ? std::abs(bias) / noise : INFINITY, end);
  log().warn("{}", warning);
  summary["warnings"].push_back(warning);
}

void TransportRate::finalize(RunContext& context) {
  if (averaged_.empty()) return;
  const double mean = meanOf(averaged_);
  auto& summary = context.summary();
  summary["qs"] = mean;
  summary["qs_star"] = mean * scale_;
  if (const auto error = blockStandardError(averaged_, static_cast<std::size_t>(blocks_)))
    summary["qs_star_stderr"] = *error * scale_;
  checkSteadyState(context, mean);
}

void TransportRate::saveState(const StateWriter& out) const {
  out.put("averaged", averaged_);
  out.put("batch_means", batch_means_);
  out.put("batch_start_times", batch_start_times_);
  out.put("open_batch", std::vector<double>{batch_sum_, static_cast<double>(batch_count_)});
}

void TransportRate::restoreState(const StateReader& in, RunContext&) {
  in.get("averaged", averaged_);
  in.get("batch_means", batch_means_);
  in.get("batch_start_times", batch_start_times_);
  std::vector<double> open_batch;
  in.get("open_batch", open_batch);
  batch_sum_ = open_batch.at(0);
  batch_count_ = static_cast<std::int64_t>(open_batch.at(1));
}

void registerTransportRate(Registrar& registrar) { registerType<TransportRate>(registrar); }

}  // namespace bedload::plugins
