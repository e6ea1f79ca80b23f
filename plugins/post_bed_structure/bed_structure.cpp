#include "bed_structure.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "bedload/beds/packing.hpp"
#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

// Mean v_x of the particles order[first, last).
double meanVelocity(const Particles& p, const std::vector<std::size_t>& order, std::size_t first, std::size_t last) {
  if (last <= first) return 0.0;
  double sum = 0.0;
  for (std::size_t k = first; k < last; ++k) sum += p.velocity(0, static_cast<Eigen::Index>(order[k]));
  return sum / static_cast<double>(last - first);
}

// One layer of grains of diameter d by the layer rule, at most `available`.
std::size_t oneLayer(const Particles& p, double packing_fraction, double diameter, std::size_t available) {
  return std::clamp<std::size_t>(layerCount(packing_fraction, p.box, 1.0, diameter), 1, available);
}

// The height below which half the volume of the particles `order` (sorted by height) lies.
double volumeMedianHeight(const Particles& p, const std::vector<std::size_t>& order) {
  double total = 0.0;
  for (const std::size_t i : order) total += std::pow(p.radius[i], 3);
  double below = 0.0;
  for (const std::size_t i : order) {
    below += std::pow(p.radius[i], 3);
    if (below >= 0.5 * total) return p.position(2, static_cast<Eigen::Index>(i));
  }
  return p.position(2, static_cast<Eigen::Index>(order.back()));
}

}  // namespace

BedStructureSample sampleBedStructure(const Particles& p, double window_depth, double packing_fraction) {
  std::vector<std::size_t> order;
  order.reserve(p.mobileCount());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) order.push_back(i);
  BedStructureSample sample;
  if (order.empty()) return sample;
  const auto height = [&](std::size_t i) { return p.position(2, static_cast<Eigen::Index>(i)); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return height(a) < height(b); });
  sample.basal_diameter = 2.0 * p.radius[order.front()];
  const std::size_t basal = oneLayer(p, packing_fraction, sample.basal_diameter, order.size());
  const std::size_t surface = oneLayer(p, packing_fraction, 2.0 * p.radius[order.back()], order.size());
  sample.basal_slip_velocity = meanVelocity(p, order, 0, basal);
  sample.surface_velocity = meanVelocity(p, order, order.size() - surface, order.size());
  std::complex<double> sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = basal; k < order.size() && height(order[k]) < -window_depth; ++k, ++count)
    sum += std::polar(1.0, std::numbers::pi * height(order[k]) / p.radius[order[k]]);
  sample.layering_order = count > 0 ? std::abs(sum) / static_cast<double>(count) : 0.0;
  sample.median_height = volumeMedianHeight(p, order);
  return sample;
}

void BedStructure::Sums::add(const BedStructureSample& s) {
  layering += s.layering_order;
  slip += s.basal_slip_velocity;
  surface += s.surface_velocity;
  median += s.median_height;
  count += 1.0;
}

ParamDecl BedStructure::validParams() {
  ParamDecl decl("Layering order, basal slip and swelling of the bed, with warnings when they grow or the grains never move");
  decl.addDouble("window_layers", "the layering order counts grains below z = -window_layers d_l").unit("1")
      .defaultValue(2.5).greaterThan(0.0);
  decl.addDouble("average_start", "samples from this time on enter the summary's means").unit("s").defaultValue(0.0)
      .atLeast(0.0);
  decl.addDouble("warning_window", "the warnings look at means over windows of this length").unit("s")
      .defaultValue(1.0).greaterThan(0.0);
  decl.addDouble("layering_warning", "warn when a window's mean layering order exceeds this").unit("1")
      .defaultValue(0.15).greaterThan(0.0).atMost(1.0);
  decl.addDouble("slip_warning", "warn when a window's basal slip exceeds this fraction of its surface velocity")
      .unit("1").defaultValue(0.01).greaterThan(0.0);
  decl.addDouble("swell_warning", "warn when a window's median grain height rises by more than this many d_l above "
                                  "its first sample (0.5: a bed swelling uniformly by one layer)")
      .unit("1").defaultValue(0.5).greaterThan(0.0);
  decl.addDouble("motion_shields", "at theta from this on the grains must move: warn at the end when no window's "
                                   "surface moved faster than 1e-3 sqrt(g d_l) (0.1: the paper's lowest theta, "
                                   "a few grains rolling)")
      .unit("1").defaultValue(0.1).greaterThan(0.0);
  return decl;
}

Ports BedStructure::ports() {
  return Ports()
      .input<Particles>("particles", "the grains, z = 0 at the bed top at rest")
      .input<BedScene>("scene", "d_l, phi_max of the layer rule and |g|")
      .output<TimeSeries>("series", "t, layering_order, basal_slip_velocity, surface_velocity");
}

BedStructure::BedStructure(const ParamSet& params)
    : window_layers_(params.getDouble("window_layers")),
      average_start_(params.getDouble("average_start")),
      warning_window_(params.getDouble("warning_window")),
      layering_warning_(params.getDouble("layering_warning")),
      slip_warning_(params.getDouble("slip_warning")),
      swell_warning_(params.getDouble("swell_warning")),
      motion_shields_(params.getDouble("motion_shields")) {
  series_ = provide<TimeSeries>("series");
  series_->addColumn("t", "s");
  series_->addColumn("layering_order", "1");
  series_->addColumn("basal_slip_velocity", "m/s");
  series_->addColumn("surface_velocity", "m/s");
}

void BedStructure::execute(RunContext& context) {
  const BedScene& scene = input<BedScene>("scene");
  const BedStructureSample sample =
      sampleBedStructure(input<Particles>("particles"), window_layers_ * scene.d_large, scene.packing_fraction);
  series_->appendRow({context.time(), sample.layering_order, sample.basal_slip_velocity, sample.surface_velocity});
  if (context.averagesOpen(context.time(), average_start_)) averaged_.add(sample);
  if (window_start_ < 0.0) first_median_ = sample.median_height;
  checkWindow(context, sample, scene);
}

void BedStructure::checkWindow(RunContext& context, const BedStructureSample& sample, const BedScene& scene) {
  if (window_start_ < 0.0) window_start_ = context.time();
  window_.add(sample);
  const double t = context.time();
  if (t - window_start_ + 1e-12 < warning_window_) return;
  const double layering = window_.layering / window_.count, slip = window_.slip / window_.count;
  const double surface = window_.surface / window_.count;
  const double rise = window_.median / window_.count - first_median_;
  median_rise_ = std::max(median_rise_, rise);
  fastest_surface_ = std::max(fastest_surface_, std::abs(surface));
  if (layering_onset_ < 0.0 && layering > layering_warning_) {
    layering_onset_ = t;
    warn(context, fmt::format("t = {:.4g} s: the bed below z = {:.3g} m orders into layers: layering order {:.3g} over "
                              "the last {:.3g} s (above {:.3g}; an amorphous bed gives ~0.05)",
                              t, -window_layers_ * scene.d_large, layering, warning_window_, layering_warning_));
  }
  const bool flowing = surface > 0.05 * std::sqrt(scene.gravity * sample.basal_diameter);
  if (slip_onset_ < 0.0 && flowing && std::abs(slip) > slip_warning_ * surface) {
    slip_onset_ = t;
    warn(context, fmt::format("t = {:.4g} s: the lowest layer of grains slides on the rough bottom at {:.3g} m/s over "
                              "the last {:.3g} s, {:.3g} % of the surface velocity {:.3g} m/s (above {:.3g} %)",
                              t, slip, warning_window_, 100.0 * slip / surface, surface, 100.0 * slip_warning_));
  }
  if (swell_onset_ < 0.0 && rise > swell_warning_ * scene.d_large) {
    swell_onset_ = t;
    warn(context, fmt::format("t = {:.4g} s: the bed swells: the height that halves its grains' volume rose by {:.3g} "
                              "d_l since the start (warning above {:.3g} d_l; a bed swelling uniformly by one layer "
                              "raises it by 0.5 d_l, bedload by under 0.1 d_l)",
                              t, rise / scene.d_large, swell_warning_));
  }
  window_ = Sums{};
  window_start_ = t;
}

void BedStructure::warn(RunContext& context, const std::string& warning) const {
  log().warn("{}", warning);
  context.summary()["warnings"].push_back(warning);
}

void BedStructure::checkMotion(RunContext& context, const BedScene& scene) const {
  const double still = 1e-3 * std::sqrt(scene.gravity * scene.d_large);
  if (fastest_surface_ < 0.0 || scene.theta < motion_shields_ || fastest_surface_ >= still) return;
  warn(context, fmt::format("the grains never moved: at theta = {:.3g} (at least {:.3g}, where grains roll) no {:.3g} s "
                            "window's surface grains moved faster than {:.3g} m/s (1e-3 sqrt(g d_l)); the fastest, "
                            "{:.3g} m/s. Is the fluid forcing coupled to the grains?",
                            scene.theta, motion_shields_, warning_window_, still, fastest_surface_));
}

void BedStructure::finalize(RunContext& context) {
  auto& summary = context.summary();
  checkMotion(context, input<BedScene>("scene"));
  if (layering_onset_ >= 0.0) summary["layering_warning_time"] = layering_onset_;
  if (slip_onset_ >= 0.0) summary["basal_slip_warning_time"] = slip_onset_;
  if (swell_onset_ >= 0.0) summary["swell_warning_time"] = swell_onset_;
  if (fastest_surface_ >= 0.0) {
    summary["median_rise"] = median_rise_;
    summary["fastest_surface_velocity"] = fastest_surface_;
  }
  if (averaged_.count == 0.0) return;
  summary["layering_order"] = averaged_.layering / averaged_.count;
  summary["basal_slip_velocity"] = averaged_.slip / averaged_.count;
  summary["surface_velocity"] = averaged_.surface / averaged_.count;
  if (averaged_.surface != 0.0) summary["basal_slip_ratio"] = averaged_.slip / averaged_.surface;
}

void BedStructure::saveState(const StateWriter& out) const {
  out.put("window", window_.values());
  out.put("averaged", averaged_.values());
  out.put("clocks", std::vector<double>{window_start_, layering_onset_, slip_onset_, swell_onset_});
  out.put("extremes", std::vector<double>{first_median_, median_rise_, fastest_surface_});
}

void BedStructure::restoreState(const StateReader& in, RunContext&) {
  std::vector<double> window, averaged, clocks, extremes;
  in.get("window", window);
  in.get("averaged", averaged);
  in.get("clocks", clocks);
  in.get("extremes", extremes);
  window_ = {window.at(0), window.at(1), window.at(2), window.at(3), window.at(4)};
  averaged_ = {averaged.at(0), averaged.at(1), averaged.at(2), averaged.at(3), averaged.at(4)};
  window_start_ = clocks.at(0);
  layering_onset_ = clocks.at(1);
  slip_onset_ = clocks.at(2);
  swell_onset_ = clocks.at(3);
  first_median_ = extremes.at(0);
  median_rise_ = extremes.at(1);
  fastest_surface_ = extremes.at(2);
}

void registerBedStructure(Registrar& registrar) { registerType<BedStructure>(registrar); }

}  // namespace bedload::plugins
