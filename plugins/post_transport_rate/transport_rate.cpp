#include "transport_rate.hpp"

#include <cmath>
#include <numeric>

#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

ParamDecl TransportRate::validParams() {
  ParamDecl decl("Transport rate Q_s and Q_s* from slice profiles, with its block-averaged error");
  decl.addDouble("d_large", "diameter of the Shields and Q_s* scaling d_l").unit("m").defaultValue(6.0e-3)
      .greaterThan(0.0);
  decl.addDouble("density_ratio", "rho_p / rho_f").unit("1").defaultValue(2.5).greaterThan(1.0);
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).greaterThan(0.0);
  decl.addDouble("average_start", "samples from this time on enter the mean").unit("s").defaultValue(0.0).atLeast(0.0);
  decl.addInt("blocks", "blocks of the error estimate").unit("1").defaultValue(10).atLeast(2);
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
      blocks_(params.getInt("blocks")) {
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
      rate += std::accumulate(column.values.begin(), column.values.end(), 0.0) * profiles.grid.thickness;
  std::vector<double> row{context.time(), rate, rate * scale_};
  if (dem_series_)
    for (const auto& column : dem_series_->columns())
      if (column.name != "t") row.push_back(column.values.empty() ? 0.0 : column.values.back());
  series_->appendRow(row);
  if (context.time() + 1e-12 >= average_start_) averaged_.push_back(rate);
}

void TransportRate::finalize(RunContext& context) {
  if (averaged_.empty()) return;
  const auto n = static_cast<double>(averaged_.size());
  const double mean = std::accumulate(averaged_.begin(), averaged_.end(), 0.0) / n;
  auto& summary = context.summary();
  summary["qs"] = mean;
  summary["qs_star"] = mean * scale_;
  const auto blocks = static_cast<std::size_t>(blocks_);
  const std::size_t per_block = averaged_.size() / blocks;
  if (per_block == 0) return;  // too few samples for an error estimate
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const double block = std::accumulate(averaged_.begin() + static_cast<std::ptrdiff_t>(b * per_block),
                                         averaged_.begin() + static_cast<std::ptrdiff_t>((b + 1) * per_block), 0.0) /
                         static_cast<double>(per_block);
    sum += block;
    sum_squares += block * block;
  }
  const double m = static_cast<double>(blocks), block_mean = sum / m;
  const double variance = std::max(0.0, (sum_squares / m - block_mean * block_mean) * m / (m - 1.0));
  summary["qs_star_stderr"] = std::sqrt(variance / m) * scale_;
}

void TransportRate::saveState(const StateWriter& out) const { out.put("averaged", averaged_); }

void TransportRate::restoreState(const StateReader& in, RunContext&) { in.get("averaged", averaged_); }

void registerTransportRate(Registrar& registrar) { registerType<TransportRate>(registrar); }

}  // namespace bedload::plugins
