// predictive_mobility (post_processor, no inputs): the paper's predictive
// model of the additional transport of a bidisperse bed (mobility_model.hpp)
// for one (theta, N_l), and optionally for a whole grid theta_list x
// n_large_layers_list in the same call.
//
// One case: summary.json gets delta_q, delta_q_star, delta_q1, delta_q2,
// delta_v, delta_v_over_sqrt_g_dl, z_1, z_2, z_i, mu_at_interface, h_w,
// applicable and model_note (why it predicts nothing, if so); profiles.h5
// /predictive/profile/ holds z, pressure_p, tau_p, mu_p and v_m from the bed
// bottom (-H = -8.5 d_l by default) to z = 0. A case with mu^p(z_i) >= mu_2 is
// refused before the run (the model does not apply). Grid: every pair, one row
// each, to /predictive/grid/ and predictive_grid.csv (cases outside the model
// are rows with applicable = 0, never clipped). Schedule it `at: start`.
#pragma once

#include <vector>

#include "bedload/core/registry.hpp"
#include "mobility_model.hpp"

namespace bedload::plugins {

class PredictiveMobility : public Node {
 public:
  static constexpr Kind kind = Kind::PostProcessor;
  static constexpr const char* type_name = "predictive_mobility";
  static ParamDecl validParams();
  static Ports ports() { return Ports(); }
  explicit PredictiveMobility(const ParamSet& params);

  void execute(RunContext& context) override;

 private:
  void writeCase(RunContext& context) const;
  void writeProfile(RunContext& context) const;
  void writeGrid(RunContext& context) const;

  MobilityScene scene_;
  MobilityRheology rheology_;
  double tolerance_, bed_height_;
  std::size_t profile_points_;
  std::vector<double> theta_list_, layers_list_;
  bool done_ = false;
};

void registerPredictiveMobility(Registrar& registrar);

}  // namespace bedload::plugins
