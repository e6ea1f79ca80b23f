// additional_transport (post_processor, no inputs): the paper's first test of
// its model, on two finished runs at the same theta: a bidisperse run
// (`mixture_run`) and its monodisperse reference (`reference_run`), each a run
// folder with summary.json and profiles.h5 (/profiles/z, phi, vx).
//
// summary.json: qs_mixture, qs_reference, increase_percent = 100 (Q_b/Q_m - 1);
// delta_q_measured (= Q_b - Q_m) and delta_q_star_measured; delta_v_measured
// (and over sqrt(g d_l)); delta_q1_profiles, delta_q2_profiles,
// delta_q_profiles (additional_transport.hpp, from the reference's profiles
// with the measured slip); delta_q_model, delta_v_model_over_sqrt_g_dl (the
// predictive model, mobility_model.hpp, for the mixture's theta and N_l);
// error_profiles_percent and error_model_percent = 100 (predicted - measured) / Q_b;
// model_applicable, z_1 (model), z_i, dsurf_bar (of the mixture). Schedule it `at: start`.
#pragma once

#include <filesystem>

#include "bedload/core/registry.hpp"
#include "mobility_model.hpp"

namespace bedload::plugins {

class MobilityComparison : public Node {
 public:
  static constexpr Kind kind = Kind::PostProcessor;
  static constexpr const char* type_name = "additional_transport";
  static ParamDecl validParams();
  static Ports ports() { return Ports(); }
  explicit MobilityComparison(const ParamSet& params);

  void execute(RunContext& context) override;

 private:
  std::filesystem::path mixture_run_, reference_run_;
  MobilityRheology rheology_;
  double slope_, density_ratio_, gravity_, tolerance_;
  bool done_ = false;
};

void registerMobilityComparison(Registrar& registrar);

}  // namespace bedload::plugins
