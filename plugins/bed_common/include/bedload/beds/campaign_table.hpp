// The campaign's table (one row per bidisperse case) and the paper's regime
// map (Chassagne et al. 2020, fig. 11 and sec. V):
//   mixed_surface            dbar_surf < mixed_surface_below (small grains reach the surface);
//   no_additional_transport  the interface at or below the creeping depth, z_i <= z_1;
//   model_valid              |error of the model| < model_error_percent;
//   interface_near_creeping  a larger error with z_i within creeping_gap d_l above z_1;
//   unexplained              a larger error with the interface well above z_1 (outside the paper's map).
// z_1 is the reference run's measured creeping depth when it has one, else the model's.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bedload::beds {

struct RegimeThresholds {
  double mixed_surface_below = 0.95;  // dbar_surf
  double model_error_percent = 10.0;  // of the bidisperse transport
  double creeping_gap = 1.0;          // in d_l
};

enum class Regime { MixedSurface, NoAdditionalTransport, ModelValid, InterfaceNearCreeping, Unexplained, Unknown };

std::string regimeName(Regime regime);
Regime classifyRegime(double dsurf_bar, double error_model_percent, double z_i, double z_1, double d_large,
                      const RegimeThresholds& thresholds);

// What the campaign knows of one bidisperse case.
struct CaseOutcome {
  std::string name;
  double theta = 0.0, n_large_layers = 0.0, size_ratio = 0.0;
  std::string status;   // completed, failed, or the reason it has no result
  std::string message;  // the failure, if any
  nlohmann::json mixture, reference, analysis;  // the summaries (null when missing)
};

// One row per case: the columns of campaign.csv (numbers NaN where unknown).
struct CampaignTable {
  std::vector<std::string> numeric_columns;
  std::vector<std::vector<double>> numbers;  // by column
  std::vector<std::string> names, statuses, regimes, messages;
};

CampaignTable buildTable(const std::vector<CaseOutcome>& cases, const RegimeThresholds& thresholds);
void writeCsv(const CampaignTable& table, const std::string& file);

}  // namespace bedload::beds
