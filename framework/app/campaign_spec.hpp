// A campaign file (`bedload campaign FILE`) and the cases it declares.
//
//   format: bedload-campaign/1
//   name: campaign_quick
//   workflow: quickstart.yaml              # relative to the campaign file
//   set: {average_time: 2.0}               # overrides of every case (NAME or COMPONENT.PARAM)
//   grid: {theta: [0.3, 0.45], n_large_layers: [1, 2]}  # these two keys only (others refused)
//   size_ratio: {theta: 0.45, n_large_layers: 2, d_small: [2.4e-3, 4.0e-3]}   # optional, d_large fixed
//               box_length: 0.09          # optional (m): one box for every size ratio (sets domain_length,
//                                         # the workflow's box in small diameters, to box_length / d_small)
//   reference: {mixture: monodisperse}     # what turns a case into its monodisperse reference
//   threads_per_case: 1
//   replicas: 1                            # beds (seeds) per case, averaged into one result (ensemble.hpp)
//   checkpoint_every: 10                   # simulated seconds between a case's checkpoints
//   regimes: {mixed_surface_below: 0.95, model_error_percent: 10, creeping_gap: 1.0}
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bedload/beds/campaign_table.hpp"

namespace bedload::app {

// The paper's campaign table and regime map (bed_common).
using beds::buildTable;
using beds::CampaignTable;
using beds::CaseOutcome;
using beds::RegimeThresholds;
using beds::writeCsv;

struct CaseSpec {
  std::string name;
  std::vector<std::string> sets;  // NAME=VALUE for `bedload run --set`
  double theta = 0.0, n_large_layers = 0.0;
  std::string reference;  // name of the reference case ("" for a reference)
};

struct CampaignSpec {
  std::string name;
  std::filesystem::path workflow;
  std::vector<std::string> common_sets, reference_sets;
  std::vector<double> thetas, layers;
  double size_theta = 0.0, size_layers = 0.0;
  std::vector<double> small_diameters;
  double size_box_length = 0.0;  // m: the size-ratio cases' box (domain_length = it / d_small); 0: the workflow's
  int threads_per_case = 1;
  int replicas = 1;  // runs per case with seeds seed, seed + 1, ...; their ensemble is the case's result
  double checkpoint_every = 10.0;  // simulated seconds
  RegimeThresholds thresholds;
};

// Reads and checks FILE; throws InputError with every problem at file:line:col.
// The campaign in `file`, with `overrides` (--set NAME=VALUE) after its own `set:`.
CampaignSpec readCampaign(const std::filesystem::path& file, const std::vector<std::string>& overrides);
// Where the campaign's folder is: `out_dir`, or runs/<campaign name>/ when it is empty.
std::filesystem::path campaignFolder(const CampaignSpec& spec, const std::filesystem::path& out_dir);
// Whether `file` is a campaign (its `format:` is bedload-campaign/1), not a workflow.
bool isCampaignFile(const std::filesystem::path& file);

// The mixtures of the grid and of the size-ratio list, and one reference per distinct set of overrides.
std::vector<CaseSpec> casesOf(const CampaignSpec& spec);

// Every case passes `bedload check`; throws InputError naming the case otherwise.
void checkCases(const CampaignSpec& spec, const std::vector<CaseSpec>& cases);

// The run folder of a case in the campaign folder `out` (with replicas, the folder of their ensemble).
std::filesystem::path caseFolder(const std::filesystem::path& out, const std::string& case_name);

// One `bedload run` of a campaign: a case, or one replica of a case.
struct CaseRun {
  std::string label;                    // "theta0.45_nl2", or "theta0.45_nl2 seed 3"
  std::filesystem::path folder;         // relative to the campaign folder
  std::vector<std::string> sets;        // the case's, and `seed=S` for a replica
  std::size_t case_index = 0;
};

// The runs of the cases: one per case, or `replicas` per case with the seeds
// of replicaSeeds(the case's seed, replicas) in their replica folders.
std::vector<CaseRun> runsOf(const CampaignSpec& spec, const std::vector<CaseSpec>& cases);

// The seeds of case `c`'s replicas (empty without replicas).
std::vector<std::uint64_t> caseSeeds(const CampaignSpec& spec, const CaseSpec& c);

// The `bedload run` options that make a case resumable: --resume and its checkpoint period.
std::vector<std::string> resumeArguments(const CampaignSpec& spec);

}  // namespace bedload::app
