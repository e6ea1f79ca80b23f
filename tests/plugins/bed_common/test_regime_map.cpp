// The regime map of a campaign table (plugins/bed_common, campaign_table.hpp): a
// synthetic table with one case of each of the paper's regimes, and the table's
// derived columns.
#include <gtest/gtest.h>

#include <cmath>

#include "bedload/beds/campaign_table.hpp"

namespace bedload::beds {
namespace {

CaseOutcome syntheticCase(const std::string& name, double dsurf_bar, double error_percent, double z_i, double z_1) {
  CaseOutcome c;
  c.name = name;
  c.status = "completed";
  c.mixture = {{"qs_star", 2.0}, {"dsurf_bar", dsurf_bar}, {"z_i", z_i}, {"d_large", 6e-3}};
  c.reference = {{"qs_star", 1.5}, {"z_1", z_1}};
  c.analysis = {{"error_model_percent", error_percent}, {"delta_q_measured", 2e-4}, {"delta_q_star_measured", 0.5},
                {"delta_q_profiles", 1e-4}, {"delta_q_model", 3e-4}, {"z_1", -1.0}};
  return c;
}

TEST(RegimeMap, OneCaseOfEachRegime) {
  const std::vector<CaseOutcome> cases = {
      syntheticCase("mixed", 0.6, 2.0, -0.006, -0.03),           // small grains at the surface
      syntheticCase("valid", 1.0, -6.0, -0.012, -0.03),          // the model within 10 %
      syntheticCase("near_creeping", 1.0, -22.0, -0.027, -0.03), // larger error, z_i 3 mm above z_1
      syntheticCase("deep", 1.0, -90.0, -0.036, -0.03),          // interface below z_1
      syntheticCase("off", 1.0, 40.0, -0.006, -0.03)};           // larger error, interface far above z_1
  const CampaignTable table = buildTable(cases, {});
  EXPECT_EQ(table.regimes, (std::vector<std::string>{"mixed_surface", "model_valid", "interface_near_creeping",
                                                     "no_additional_transport", "unexplained"}));
  const auto column = [&table](const std::string& name) {
    return table.numbers[static_cast<std::size_t>(
        std::find(table.numeric_columns.begin(), table.numeric_columns.end(), name) - table.numeric_columns.begin())];
  };
  EXPECT_DOUBLE_EQ(column("delta_q_star_model")[0], 3e-4 * 0.5 / 2e-4) << "Delta Q* in the measured one's scale";
  EXPECT_DOUBLE_EQ(column("z_1")[0], -0.03) << "the reference's measured z_1 before the model's";
}

TEST(RegimeMap, ThresholdsAreParameters) {
  RegimeThresholds strict;
  strict.model_error_percent = 5.0;
  EXPECT_EQ(classifyRegime(1.0, -6.0, -0.012, -0.03, 6e-3, {}), Regime::ModelValid);
  EXPECT_EQ(classifyRegime(1.0, -6.0, -0.012, -0.03, 6e-3, strict), Regime::Unexplained);
  EXPECT_EQ(classifyRegime(NAN, -6.0, -0.012, -0.03, 6e-3, {}), Regime::Unknown) << "a case without results";
}

}  // namespace
}  // namespace bedload::beds
