#include "mobility_comparison.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "additional_transport.hpp"
#include "bedload/io/output_store.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

struct FinishedRun {
  nlohmann::json summary;
  TransportProfiles profiles;
};

FinishedRun readRun(const std::filesystem::path& folder) {
  std::ifstream in(folder / "summary.json");
  if (!in) throw std::runtime_error("no summary.json in " + folder.string() + " (is it a finished run folder?)");
  FinishedRun run{nlohmann::json::parse(in), {}};
  for (const char* key : {"qs", "theta", "d_small", "d_large", "n_large_layers", "z_i"})
    if (!run.summary.contains(key) || !run.summary[key].is_number())
      throw std::runtime_error(folder.string() + "/summary.json has no '" + std::string(key) +
                               "': not a finished bedload run with its averages");
  const auto h5 = folder / "profiles.h5";
  run.profiles = {readDoubles(h5, "/profiles/z"), readDoubles(h5, "/profiles/phi"), readDoubles(h5, "/profiles/vx")};
  return run;
}

double number(const nlohmann::json& summary, const char* key) { return summary[key].get<double>(); }

}  // namespace

ParamDecl MobilityComparison::validParams() {
  ParamDecl decl("Additional transport of a bidisperse run over its monodisperse reference, measured and predicted");
  decl.addString("mixture_run", "run folder of the bidisperse run");
  decl.addString("reference_run", "run folder of the monodisperse reference at the same theta");
  decl.addDouble("slope", "tan(a) of both runs (for the predictive model)").unit("1").defaultValue(0.1).greaterThan(0.0)
      .sceneConstant("slope");
  decl.addDouble("density_ratio", "rho_p / rho_f of both runs").unit("1").defaultValue(2.5).greaterThan(1.0)
      .sceneConstant("density_ratio");
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).greaterThan(0.0)
      .sceneConstant("gravity");
  declareModelParams(decl);
  return decl;
}

MobilityComparison::MobilityComparison(const ParamSet& params)
    : mixture_run_(params.getString("mixture_run")),
      reference_run_(params.getString("reference_run")),
      rheology_(rheologyOf(params)),
      slope_(params.getDouble("slope")),
      density_ratio_(params.getDouble("density_ratio")),
      gravity_(params.getDouble("gravity")),
      tolerance_(params.getDouble("tolerance")) {}

void MobilityComparison::execute(RunContext& context) {
  if (done_) return;
  done_ = true;
  const FinishedRun mixture = readRun(mixture_run_), reference = readRun(reference_run_);
  const auto& m = mixture.summary;
  if (std::abs(number(m, "theta") - number(reference.summary, "theta")) > 1e-9)
    throw std::runtime_error("the runs are at different theta: " + m["theta"].dump() + " and " +
                             reference.summary["theta"].dump());
  const double d_small = number(m, "d_small"), d_large = number(m, "d_large"), z_i = number(m, "z_i");
  const double qs_mixture = number(m, "qs"), qs_reference = number(reference.summary, "qs");
  const double scale = std::sqrt((density_ratio_ - 1.0) * gravity_ * std::pow(d_large, 3));
  const double velocity_scale = std::sqrt(gravity_ * d_large);
  const ProfileTransport profiles =
      additionalTransportFromProfiles(reference.profiles, mixture.profiles, z_i, d_large / d_small);
  MobilityScene scene;
  scene.theta = number(m, "theta");
  scene.n_large_layers = number(m, "n_large_layers");
  scene.d_small = d_small;
  scene.d_large = d_large;
  scene.slope = slope_;
  scene.density = density_ratio_ * scene.fluid_density;
  scene.gravity = gravity_;
  const MobilityPrediction model = MobilityModel(scene, rheology_).predict(tolerance_);
  const double measured = qs_mixture - qs_reference;
  auto& summary = context.summary();
  summary["theta"] = scene.theta;
  summary["n_large_layers"] = scene.n_large_layers;
  summary["qs_mixture"] = qs_mixture;
  summary["qs_reference"] = qs_reference;
  summary["increase_percent"] = 100.0 * (qs_mixture / qs_reference - 1.0);
  summary["delta_q_measured"] = measured;
  summary["delta_q_star_measured"] = measured / scale;
  summary["delta_v_measured"] = profiles.delta_v;
  summary["delta_v_measured_over_sqrt_g_dl"] = profiles.delta_v / velocity_scale;
  summary["delta_q1_profiles"] = profiles.delta_q1;
  summary["delta_q2_profiles"] = profiles.delta_q2;
  summary["delta_q_profiles"] = profiles.delta_q;
  summary["error_profiles_percent"] = 100.0 * (profiles.delta_q - measured) / qs_mixture;
  summary["model_applicable"] = model.applicable;
  summary["delta_q_model"] = model.delta_q;
  summary["delta_v_model_over_sqrt_g_dl"] = model.delta_v_over_sqrt_g_dl;
  summary["error_model_percent"] = 100.0 * (model.delta_q - measured) / qs_mixture;
  summary["z_1"] = model.z_1;
  summary["z_i"] = z_i;
  if (m.contains("dsurf_bar")) summary["dsurf_bar"] = m["dsurf_bar"];
  log().info("Delta Q measured {:.4g}, from the profiles {:.4g} ({:+.1f} %), model {:.4g} ({:+.1f} %) m^2/s; "
             "Delta v measured {:.3g} sqrt(g d_l)",
             measured, profiles.delta_q, summary["error_profiles_percent"].get<double>(), model.delta_q,
             summary["error_model_percent"].get<double>(), profiles.delta_v / velocity_scale);
}

void registerMobilityComparison(Registrar& registrar) { registerType<MobilityComparison>(registrar); }

}  // namespace bedload::plugins
