#include "bedload/beds/campaign_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace bedload::beds {

namespace {

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

double numberOr(const nlohmann::json& summary, const char* key, double fallback = kUnknown) {
  return summary.is_object() && summary.contains(key) && summary[key].is_number() ? summary[key].get<double>()
                                                                                   : fallback;
}

// What a run cost: its wall time times its threads, in hours (NaN without them, as for an ensemble).
double coreHours(const nlohmann::json& summary) {
  return numberOr(summary, "wall_seconds") * numberOr(summary, "threads") / 3600.0;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return quoted + "\"";
}

}  // namespace

std::string regimeName(Regime regime) {
  switch (regime) {
    case Regime::MixedSurface: return "mixed_surface";
    case Regime::NoAdditionalTransport: return "no_additional_transport";
    case Regime::ModelValid: return "model_valid";
    case Regime::InterfaceNearCreeping: return "interface_near_creeping";
    case Regime::Unexplained: return "unexplained";
    case Regime::Unknown: break;
  }
  return "unknown";
}

Regime classifyRegime(double dsurf_bar, double error_model_percent, double z_i, double z_1, double d_large,
                      const RegimeThresholds& thresholds) {
  if (std::isnan(dsurf_bar) || std::isnan(z_i) || std::isnan(z_1)) return Regime::Unknown;
  if (dsurf_bar < thresholds.mixed_surface_below) return Regime::MixedSurface;
  if (z_i <= z_1) return Regime::NoAdditionalTransport;
  if (std::isnan(error_model_percent)) return Regime::Unknown;
  if (std::abs(error_model_percent) < thresholds.model_error_percent) return Regime::ModelValid;
  if (z_i - z_1 < thresholds.creeping_gap * d_large) return Regime::InterfaceNearCreeping;
  return Regime::Unexplained;
}

CampaignTable buildTable(const std::vector<CaseOutcome>& cases, const RegimeThresholds& thresholds) {
  CampaignTable table;
  table.numeric_columns = {"theta", "n_large_layers", "size_ratio", "qs_star", "qs_star_stderr", "qs_star_reference",
                           "increase_percent", "dsurf_bar", "delta_q_star_measured", "delta_q_star_profiles",
                           "delta_q_star_model", "error_profiles_percent", "error_model_percent",
                           "delta_v_measured_over_sqrt_g_dl", "delta_v_model_over_sqrt_g_dl", "z_1", "z_i",
                           "core_hours", "core_hours_reference"};
  table.numbers.assign(table.numeric_columns.size(), {});
  for (const CaseOutcome& c : cases) {
    const auto& a = c.analysis;
    const double d_large = numberOr(c.mixture, "d_large", 6.0e-3);
    // Delta Q* of the profiles and of the model, in the measured one's scale.
    const double scale = numberOr(a, "delta_q_star_measured") / numberOr(a, "delta_q_measured");
    const double z_1 = numberOr(c.reference, "z_1", numberOr(a, "z_1"));
    const double z_i = numberOr(c.mixture, "z_i");
    const std::vector<double> row = {c.theta, c.n_large_layers, c.size_ratio, numberOr(c.mixture, "qs_star"),
                                     numberOr(c.mixture, "qs_star_stderr"), numberOr(c.reference, "qs_star"),
                                     numberOr(a, "increase_percent"), numberOr(c.mixture, "dsurf_bar"),
                                     numberOr(a, "delta_q_star_measured"), numberOr(a, "delta_q_profiles") * scale,
                                     numberOr(a, "delta_q_model") * scale, numberOr(a, "error_profiles_percent"),
                                     numberOr(a, "error_model_percent"), numberOr(a, "delta_v_measured_over_sqrt_g_dl"),
                                     numberOr(a, "delta_v_model_over_sqrt_g_dl"), z_1, z_i,
                                     coreHours(c.mixture), coreHours(c.reference)};
    for (std::size_t k = 0; k < row.size(); ++k) table.numbers[k].push_back(row[k]);
    table.names.push_back(c.name);
    table.statuses.push_back(c.status);
    table.messages.push_back(c.message);
    table.regimes.push_back(regimeName(classifyRegime(numberOr(c.mixture, "dsurf_bar"),
                                                      numberOr(a, "error_model_percent"), z_i, z_1, d_large, thresholds)));
  }
  return table;
}

void writeCsv(const CampaignTable& table, const std::string& file) {
  std::ofstream out(file + ".tmp");
  out << "case,status";
  for (const auto& column : table.numeric_columns) out << ',' << column;
  out << ",regime,message\n";
  for (std::size_t row = 0; row < table.names.size(); ++row) {
    out << csvField(table.names[row]) << ',' << table.statuses[row];
    for (const auto& column : table.numbers) out << ',' << (std::isnan(column[row]) ? "" : fmt::format("{:.8g}", column[row]));
    out << ',' << table.regimes[row] << ',' << csvField(table.messages[row]) << '\n';
  }
  out.close();
  std::rename((file + ".tmp").c_str(), file.c_str());
}

}  // namespace bedload::beds
