// `bedload campaign FILE`: a sweep of a bedload workflow (Chassagne et al.
// 2020, figs. 7-11), its monodisperse references, the analysis of each pair,
// and one table.
//
//   format: bedload-campaign/1
//   name: campaign_quick
//   workflow: quickstart.yaml              # relative to the campaign file
//   set: {average_time: 2.0}               # overrides of every case (NAME or COMPONENT.PARAM)
//   grid: {theta: [0.3, 0.45], n_large_layers: [1, 2]}
//   size_ratio: {theta: 0.45, n_large_layers: 2, d_small: [2.4e-3, 4.0e-3]}   # optional, d_large fixed
//   reference: {mixture: monodisperse}     # what turns a case into its monodisperse reference
//   threads_per_case: 1
//   regimes: {mixed_surface_below: 0.95, model_error_percent: 10, creeping_gap: 1.0}
//
// `bedload campaign FILE --set NAME=VALUE` adds an override to every case (after `set:`).
// Each case runs `bedload run WORKFLOW --set ...` in <out>/cases/<case>/ (beds
// cached in <out>/cases/bed_cache, shared by all cases); up to
// threads / threads_per_case cases at once. A case whose summary.json says
// `completed` is skipped, so a stopped campaign resumes where it stopped; a
// failed case is recorded with its message and the others go on. Each mixture
// and its reference are then compared by the `additional_transport`
// post-processor (<out>/analysis/<case>/), and <out>/campaign.csv and
// <out>/campaign.h5 gather one row per mixture case: theta, N_l, r, Q_s* and
// its error, the reference's Q_s*, the increase in percent, dbar_surf, the
// measured, profile-predicted and model-predicted Delta Q* with their errors
// (percent of Q_b), Delta v, z_1, z_i and the regime (campaign_table.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bedload::app {

struct CampaignArguments {
  std::filesystem::path file;
  std::vector<std::string> overrides;  // --set NAME=VALUE for every case, after the file's `set:`
  std::filesystem::path out_dir;  // empty: runs/<campaign name>/
  int threads = 1;
};

int campaignCommand(const CampaignArguments& arguments);

}  // namespace bedload::app
