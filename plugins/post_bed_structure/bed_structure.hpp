// bed_structure (post_processor): two diagnostics of the bed's structure, at
// each call, so that a bed that orders into layers or slides on its rough
// bottom is seen while the run goes on.
//
//  - Layering order of the deep bed: over the mobile grains whose centre lies
//    below z = -window_layers d_l (z = 0 at the bed top at rest), less the lowest
//    layer (the bottom imprints its own order on it),
//        S = | sum_j exp(2 pi i z_j / d_j) | / N,
//    0 for an amorphous packing (about 1 / sqrt(N) from sampling noise), 1 for
//    flat layers one diameter apart.
//  - Basal slip velocity: the mean streamwise velocity of the lowest layer of
//    mobile grains, the lowest n_b of them, n_b = phi_max L_x L_y d_b /
//    (pi d_b^3 / 6) with d_b the diameter of the lowest grain (one layer by
//    the paper's layer rule); against it the surface velocity, the mean of
//    the highest layer's worth of grains (d of the highest grain).
//  - Swelling: the volume-weighted median height of the mobile grains (half
//    their volume lies below it), against its first sample. Bedload dilates
//    the top of the bed and leaves the lower half packed: over the shipped
//    scenes it moved by -0.2 to +0.06 d_l; a bed that swells uniformly by one
//    layer raises it by d_l / 2.
// d_l, phi_max, |g| and theta are the scene's (the bed's `scene` port).
// Series (t, layering_order, basal_slip_velocity, surface_velocity). Over
// windows of `warning_window` s a warning is logged, once for each, when the
// window's mean layering order exceeds `layering_warning`, its basal slip
// exceeds `slip_warning` of its surface velocity once the surface moves
// (faster than 0.05 sqrt(g d_b)), or its median height has risen by more than
// `swell_warning` d_l; at the end, when theta >= `motion_shields` and no
// window's surface moved faster than 1e-3 sqrt(g d_l) (the grains never
// moved). Each warning also goes to summary.json's `warnings`, with the time
// of each first warning and the means from `average_start` on (layering_order,
// basal_slip_velocity, surface_velocity, basal_slip_ratio), `median_rise` (the
// largest window's rise, m) and `fastest_surface_velocity` (of the windows).
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bedload/core/registry.hpp"
#include "bedload/beds/bed_scene.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/data/time_series.hpp"

namespace bedload::plugins {

// One sample of the diagnostics.
struct BedStructureSample {
  double layering_order = 0.0, basal_slip_velocity = 0.0, surface_velocity = 0.0;
  double basal_diameter = 0.0;  // d_b of the lowest grain (m)
  double median_height = 0.0;   // half the mobile grains' volume lies below (m)
};

// The diagnostics of `particles` now (window_depth > 0 m below z = 0).
BedStructureSample sampleBedStructure(const Particles& particles, double window_depth, double packing_fraction);

class BedStructure : public Node {
 public:
  static constexpr Kind kind = Kind::PostProcessor;
  static constexpr const char* type_name = "bed_structure";
  static ParamDecl validParams();
  static Ports ports();
  explicit BedStructure(const ParamSet& params);

  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;

 private:
  // Running sums of (layering order, basal slip, surface velocity, median height) and their count.
  struct Sums {
    double layering = 0.0, slip = 0.0, surface = 0.0, median = 0.0, count = 0.0;
    void add(const BedStructureSample& s);
    std::vector<double> values() const { return {layering, slip, surface, median, count}; }
  };
  void checkWindow(RunContext& context, const BedStructureSample& sample, const BedScene& scene);
  void warn(RunContext& context, const std::string& warning) const;
  void checkMotion(RunContext& context, const BedScene& scene) const;

  double window_layers_, average_start_, warning_window_, layering_warning_, slip_warning_, swell_warning_;
  double motion_shields_;
  std::shared_ptr<TimeSeries> series_;
  Sums window_, averaged_;
  double window_start_ = -1.0;
  double layering_onset_ = -1.0, slip_onset_ = -1.0, swell_onset_ = -1.0;  // time of the first warning, -1: none
  double first_median_ = 0.0, median_rise_ = -INFINITY;  // m
  double fastest_surface_ = -1.0;                        // over the windows (m/s), -1: no window yet
};

void registerBedStructure(Registrar& registrar);

}  // namespace bedload::plugins
