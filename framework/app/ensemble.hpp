// Replicas: K runs of one case that differ only in the seed of their bed, and
// the ensemble result that `bedload run --replicas K` and a campaign's
// `replicas: K` write from them.
//
// Two beds built from different seeds keep different transport rates for as
// long as they are run (bed-to-bed differences of a few percent in Q_s*, far
// above the standard error that the time series of one bed gives), so one
// long run on one bed does not measure its own error. K replicas do: the
// ensemble's error is the standard error between replicas,
//   s_K = sqrt( sum_k (Q_k - Q_mean)^2 / (K - 1) ) / sqrt(K),
// which holds bed-to-bed and time-averaging noise alike.
//
// Layout: the replicas run in FOLDER/replicas/seed<S>/ (S = the workflow's
// seed + 0 ... K - 1). FOLDER/summary.json then holds
//   - every number that all replicas report: their mean (`wall_seconds`:
//     their sum, the ensemble's cost);
//   - `qs_star_stderr`: the standard error between replicas (above), and
//     `qs_star_stderr_within`: sqrt(sum_k e_k^2) / K from each replica's own
//     series error e_k (what the time series alone would claim);
//   - `replicas` (K), `seeds`, and `replica_results`: each replica's seed,
//     folder, status, Q_s*, its series error and wall time;
//   - `status`: completed when every replica completed, else failed with the
//     replicas that did not.
// FOLDER/profiles.h5 holds each /profiles/ dataset averaged over the replicas
// on the first replica's z axis (the others interpolated linearly onto it,
// their bed tops differ by a fraction of a grain; the grain averages v_x, v_z,
// d_mean, shear rate, mu_p and I weighted by each replica's phi),
// /profiles_stderr/ with the standard error between replicas (those with grains
// there, for the grain averages), and /meta/ (the first replica's resolved
// workflow, versions, the seeds). Each replica's series stays in its folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bedload/workflow/workflow.hpp"

namespace bedload::app {

// The run folder of the replica with seed `seed` of the ensemble in `folder`.
std::filesystem::path replicaFolder(const std::filesystem::path& folder, std::uint64_t seed);

// True when `workflow` declares the parameter `seed`, the one replicas vary.
bool declaresSeed(const Workflow& workflow);

// The seeds of K replicas from the workflow's seed.
std::vector<std::uint64_t> replicaSeeds(std::uint64_t first_seed, int replicas);

// Writes folder/summary.json and folder/profiles.h5 from the replicas with
// `seeds`; returns the summary. Replicas without results make the ensemble's
// status "failed" (and its profiles are left out).
nlohmann::json writeEnsemble(const std::filesystem::path& folder, const std::vector<std::uint64_t>& seeds);

}  // namespace bedload::app
