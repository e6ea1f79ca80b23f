#include "predictive_mobility.hpp"

#include <spdlog/spdlog.h>

#include <fstream>

#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

MobilityScene sceneOf(const ParamSet& params) {
  MobilityScene scene;
  scene.theta = params.getDouble("theta");
  scene.n_large_layers = params.getDouble("n_large_layers");
  scene.d_small = params.getDouble("d_small");
  scene.d_large = params.getDouble("d_large");
  scene.slope = params.getDouble("slope");
  scene.density = params.getDouble("density");
  scene.fluid_density = params.getDouble("fluid_density");
  scene.gravity = params.getDouble("gravity");
  return scene;
}

void checkModel(const ParamSet& params, std::vector<ParamIssue>& issues) {
  if (params.getDouble("d_small") > params.getDouble("d_large"))
    issues.push_back({"d_small", "d_small must not exceed d_large"});
  if (params.getDouble("mu_2") <= params.getDouble("mu_1")) issues.push_back({"mu_2", "mu_2 must exceed mu_1"});
  if (params.getDouble("fluid_density") >= params.getDouble("density"))
    issues.push_back({"fluid_density", "the grains must be denser than the fluid"});
  if (!issues.empty()) return;
  const MobilityPrediction prediction = MobilityModel(sceneOf(params), rheologyOf(params)).predict(1e-6);
  if (!prediction.applicable)
    issues.push_back({"n_large_layers", "the model does not apply: " + prediction.reason +
                                            " (the layer of large grains is too thin for this theta)"});
}

void writeCsv(const std::filesystem::path& file, const std::vector<std::string>& names,
              const std::vector<std::vector<double>>& columns) {
  std::ofstream out(file);
  for (std::size_t c = 0; c < names.size(); ++c) out << names[c] << (c + 1 < names.size() ? ',' : '\n');
  for (std::size_t row = 0; row < columns.front().size(); ++row)
    for (std::size_t c = 0; c < columns.size(); ++c)
      out << fmt::format("{:.10g}", columns[c][row]) << (c + 1 < columns.size() ? ',' : '\n');
}

}  // namespace

ParamDecl PredictiveMobility::validParams() {
  ParamDecl decl("The paper's predictive model of the additional transport of a bidisperse bed (no DEM)");
  decl.addDouble("theta", "Shields number on d_large").unit("1").defaultValue(0.45).greaterThan(0.0);
  decl.addDouble("n_large_layers", "N_l, layers of large grains over the small ones").unit("1").defaultValue(2.0)
      .greaterThan(0.0);
  decl.addDouble("d_small", "small diameter d_s").unit("m").defaultValue(3.0e-3).greaterThan(0.0);
  decl.addDouble("d_large", "large diameter d_l").unit("m").defaultValue(6.0e-3).greaterThan(0.0);
  decl.addDouble("slope", "tan(a)").unit("1").defaultValue(0.1).greaterThan(0.0)
      .sceneConstant("slope");
  decl.addDouble("density", "grain density rho_p").unit("kg/m^3").defaultValue(2500.0).greaterThan(0.0)
      .sceneConstant("grain_density");
  decl.addDouble("fluid_density", "rho_f").unit("kg/m^3").defaultValue(1000.0).greaterThan(0.0)
      .sceneConstant("fluid_density");
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).greaterThan(0.0)
      .sceneConstant("gravity");
  declareModelParams(decl);
  decl.addDouble("bed_height", "depth of the written profile, in d_large").unit("1").defaultValue(8.5).greaterThan(0.0);
  decl.addInt("profile_points", "points of the written profile").unit("1").defaultValue(400).atLeast(2);
  decl.addDoubleList("theta_list", "grid: Shields numbers (with n_large_layers_list)").unit("1")
      .defaultValue(std::vector<double>{}).greaterThan(0.0);
  decl.addDoubleList("n_large_layers_list", "grid: layers of large grains").unit("1")
      .defaultValue(std::vector<double>{}).greaterThan(0.0);
  decl.addCrossCheck(checkModel);
  return decl;
}

PredictiveMobility::PredictiveMobility(const ParamSet& params)
    : scene_(sceneOf(params)),
      rheology_(rheologyOf(params)),
      tolerance_(params.getDouble("tolerance")),
      bed_height_(params.getDouble("bed_height") * params.getDouble("d_large")),
      profile_points_(static_cast<std::size_t>(params.getInt("profile_points"))),
      theta_list_(params.getDoubleList("theta_list")),
      layers_list_(params.getDoubleList("n_large_layers_list")) {}

void PredictiveMobility::execute(RunContext& context) {
  if (done_) return;
  writeCase(context);
  writeProfile(context);
  if (!theta_list_.empty() && !layers_list_.empty()) writeGrid(context);
  context.output().flush();
  done_ = true;
}

void PredictiveMobility::writeCase(RunContext& context) const {
  const MobilityPrediction p = MobilityModel(scene_, rheology_).predict(tolerance_);
  auto& summary = context.summary();
  for (const auto& [key, value] :
       {std::pair{"delta_q", p.delta_q}, {"delta_q_star", p.delta_q_star}, {"delta_q1", p.delta_q1},
        {"delta_q2", p.delta_q2}, {"delta_v", p.delta_v}, {"delta_v_over_sqrt_g_dl", p.delta_v_over_sqrt_g_dl},
        {"z_1", p.z_1}, {"z_2", p.z_2}, {"z_i", p.z_i}, {"mu_at_interface", p.mu_at_interface}, {"h_w", p.water_depth},
        {"theta", scene_.theta}})
    summary[key] = value;
  summary["applicable"] = p.applicable;
  summary["model_note"] = p.reason;
  summary["quadrature_evaluations"] = p.evaluations;
  log().info("theta = {:.3g}, N_l = {:.3g}: Delta v = {:.4g} sqrt(g d_l), Delta Q* = {:.4g} (Q1 {:.3g}, Q2 {:.3g} m^2/s), "
             "z_1 = {:.4g} m, z_i = {:.4g} m{}",
             scene_.theta, scene_.n_large_layers, p.delta_v_over_sqrt_g_dl, p.delta_q_star, p.delta_q1, p.delta_q2, p.z_1,
             p.z_i, p.reason.empty() ? "" : "; " + p.reason);
}

void PredictiveMobility::writeProfile(RunContext& context) const {
  const MobilityModel model(scene_, rheology_);
  std::vector<double> z(profile_points_), pressure(z.size()), stress(z.size()), friction(z.size()), velocity(z.size());
  for (std::size_t k = 0; k < z.size(); ++k) {
    // Cell centres of a uniform grid on [-H, 0], so P > 0 everywhere.
    z[k] = -bed_height_ + (static_cast<double>(k) + 0.5) * bed_height_ / static_cast<double>(z.size());
    pressure[k] = model.pressure(z[k]);
    stress[k] = model.shearStress(z[k]);
    friction[k] = model.friction(z[k]);
    velocity[k] = friction[k] < rheology_.mu_2 ? model.velocity(z[k], tolerance_) : NAN;  // no inverse above z_2
  }
  OutputStore& out = context.output();
  out.writeDoubles("/predictive/profile/z", z, "m");
  out.writeDoubles("/predictive/profile/pressure_p", pressure, "Pa");
  out.writeDoubles("/predictive/profile/tau_p", stress, "Pa");
  out.writeDoubles("/predictive/profile/mu_p", friction, "1");
  out.writeDoubles("/predictive/profile/v_m", velocity, "m/s");
}

void PredictiveMobility::writeGrid(RunContext& context) const {
  const std::vector<std::string> names = {"theta", "n_large_layers", "delta_q_star", "delta_q", "delta_v_over_sqrt_g_dl",
                                          "z_1", "z_i", "mu_at_interface", "applicable"};
  std::vector<std::vector<double>> columns(names.size());
  for (const double theta : theta_list_) {
    for (const double layers : layers_list_) {
      MobilityScene scene = scene_;
      scene.theta = theta;
      scene.n_large_layers = layers;
      const MobilityPrediction p = MobilityModel(scene, rheology_).predict(tolerance_);
      const std::vector<double> row = {theta, layers, p.delta_q_star, p.delta_q, p.delta_v_over_sqrt_g_dl,
                                       p.z_1, p.z_i, p.mu_at_interface, p.applicable ? 1.0 : 0.0};
      for (std::size_t c = 0; c < row.size(); ++c) columns[c].push_back(row[c]);
    }
  }
  for (std::size_t c = 0; c < names.size(); ++c) context.output().writeDoubles("/predictive/grid/" + names[c], columns[c]);
  writeCsv(context.runDirectory() / "predictive_grid.csv", names, columns);
  context.summary()["grid_cases"] = columns.front().size();
}

void registerPredictiveMobility(Registrar& registrar) { registerType<PredictiveMobility>(registrar); }

}  // namespace bedload::plugins
