// `bedload campaign FILE`: a sweep of a bedload workflow (Chassagne et al.
// 2020, figs. 7-11), its monodisperse references, the analysis of each pair,
// and one table.
//
// The campaign file is described in campaign_spec.hpp.
//
// `bedload campaign FILE --set NAME=VALUE` adds an override to every case (after `set:`).
// Each case runs `bedload run WORKFLOW --set ... --resume --checkpoint-every S`
// in <out>/cases/<case>/ (beds cached in <out>/cases/bed_cache, shared by all
// cases); up to threads / threads_per_case cases at once, on each rank under
// `mpirun -n K` (campaign_mpi.hpp). A case whose summary.json says `completed`
// is skipped and an unfinished one continues from its checkpoint, so a stopped
// or killed campaign resumes where it stopped; a failed case is recorded with
// its message and the others go on. `--emit-slurm DIR` writes a SLURM job
// array of the cases instead (campaign_slurm.hpp) and `--collect` only builds
// the table from the cases finished so far; `--estimate` prints what the runs
// still to do will cost (campaign_estimate.hpp). Each mixture
// and its reference are then compared by the `additional_transport`
// post-processor (<out>/analysis/<case>/), and <out>/campaign.csv and
// <out>/campaign.h5 gather one row per mixture case: theta, N_l, r, Q_s* and
// its error, the reference's Q_s*, the increase in percent, dbar_surf, the
// measured, profile-predicted and model-predicted Delta Q* with their errors
// (percent of Q_b), Delta v, z_1, z_i, the regime (bedload/beds/campaign_table.hpp)
// and what the mixture and its reference cost in core-hours.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bedload::app {

struct CampaignArguments {
  std::filesystem::path file;
  std::vector<std::string> overrides;  // --set NAME=VALUE for every case, after the file's `set:`
  std::filesystem::path out_dir;  // empty: runs/<campaign name>/
  int threads = 1;  // per rank under MPI
  std::filesystem::path slurm_dir;  // --emit-slurm: write the job array here, run nothing
  bool collect = false;  // --collect: analyse the finished cases and write the table, run nothing
  bool estimate = false;  // --estimate: print the cost of the runs still to do, run nothing
};

int campaignCommand(const CampaignArguments& arguments);

}  // namespace bedload::app
