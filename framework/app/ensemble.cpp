#include "ensemble.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bedload/io/output_store.hpp"
#include "bedload/runtime/simulation.hpp"
#include "commands.hpp"

namespace bedload::app {

namespace {

struct Replica {
  std::uint64_t seed;
  std::filesystem::path folder;
  nlohmann::json summary;  // null without one
  bool completed() const { return summary.is_object() && summary.value("status", "") == "completed"; }
};

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// Standard error of the mean between the values (0 for fewer than two).
double standardError(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double m = mean(values);
  double squares = 0.0;
  for (const double v : values) squares += (v - m) * (v - m);
  return std::sqrt(squares / static_cast<double>(values.size() - 1) / static_cast<double>(values.size()));
}

std::vector<double> numbersOf(const std::vector<Replica>& replicas, const std::string& key) {
  std::vector<double> values;
  for (const auto& r : replicas)
    if (r.summary.contains(key) && r.summary[key].is_number()) values.push_back(r.summary[key].get<double>());
  return values;
}

// Every scalar the replicas share: numbers averaged, strings and booleans kept when all agree.
nlohmann::json sharedScalars(const std::vector<Replica>& replicas) {
  nlohmann::json shared = nlohmann::json::object();
  for (const auto& item : replicas.front().summary.items()) {
    // Named copies, not a structured binding: the lambda below captures them, which clang 14 refuses.
    const std::string& key = item.key();
    const nlohmann::json& first = item.value();
    if (first.is_number()) {
      const auto values = numbersOf(replicas, key);
      if (values.size() == replicas.size()) shared[key] = mean(values);
    } else if (first.is_string() || first.is_boolean()) {
      const bool agree = std::all_of(replicas.begin(), replicas.end(), [&](const Replica& r) {
        return r.summary.contains(key) && r.summary[key] == first;
      });
      if (agree) shared[key] = first;
    }
  }
  return shared;
}

nlohmann::json replicaResult(const Replica& r) {
  nlohmann::json result = {{"seed", r.seed}, {"folder", r.folder.string()}};
  if (!r.summary.is_object()) {
    result["status"] = "missing";
    return result;
  }
  for (const char* key : {"status", "message", "qs_star", "qs_star_stderr", "qs", "theta_reynolds", "dsurf_bar",
                          "wall_seconds", "simulated_time"})
    if (r.summary.contains(key)) result[key] = r.summary[key];
  return result;
}

nlohmann::json ensembleSummary(const std::vector<Replica>& replicas) {
  nlohmann::json summary = sharedScalars(replicas);
  const auto k = static_cast<double>(replicas.size());
  summary["wall_seconds"] = mean(numbersOf(replicas, "wall_seconds")) * k;
  if (const auto qs_star = numbersOf(replicas, "qs_star"); qs_star.size() == replicas.size()) {
    summary["qs_star_stderr"] = standardError(qs_star);
    double squares = 0.0;
    for (const double e : numbersOf(replicas, "qs_star_stderr")) squares += e * e;
    summary["qs_star_stderr_within"] = std::sqrt(squares) / k;
    summary["qs_stderr"] = standardError(numbersOf(replicas, "qs"));
  }
  summary["seed"] = replicas.front().seed;
  summary["replicas"] = replicas.size();
  summary["seeds"] = nlohmann::json::array();
  summary["replica_results"] = nlohmann::json::array();
  nlohmann::json warnings = nlohmann::json::array();
  for (const auto& r : replicas) {
    summary["seeds"].push_back(r.seed);
    summary["replica_results"].push_back(replicaResult(r));
    if (r.summary.is_object() && r.summary.contains("warnings"))
      for (const auto& w : r.summary["warnings"]) warnings.push_back(fmt::format("seed {}: {}", r.seed, w.get<std::string>()));
  }
  if (!warnings.empty()) summary["warnings"] = warnings;
  return summary;
}

// Linear interpolation of (z, values) at `at`, held at the end values outside z's range.
double interpolate(const std::vector<double>& z, const std::vector<double>& values, double at) {
  if (at <= z.front()) return values.front();
  if (at >= z.back()) return values.back();
  const auto upper = static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), at) - z.begin());
  const double w = (at - z[upper - 1]) / (z[upper] - z[upper - 1]);
  return (1.0 - w) * values[upper - 1] + w * values[upper];
}

// Profiles that are means over the grains at a height: their ensemble is weighted by each
// replica's solid fraction there, as a run's own time average is (a replica with no grain at
// a height does not pull the mean to 0).
constexpr const char* kGrainAverages[] = {"vx", "vz", "d_mean", "shear_rate", "mu_p", "inertial_number"};

// The dataset `name` of a replica's /profiles/ on `axis` (empty when it has none of the length of its z).
std::vector<double> profileOn(const std::vector<NamedValues>& group, const std::string& name,
                              const std::vector<double>& axis) {
  const auto find = [&group](const std::string& wanted) {
    return std::find_if(group.begin(), group.end(), [&](const NamedValues& d) { return d.name == wanted; });
  };
  const auto z = find("z"), values = find(name);
  if (z == group.end() || values == group.end() || values->values.size() != z->values.size()) return {};
  std::vector<double> on_axis;
  for (const double at : axis) on_axis.push_back(interpolate(z->values, values->values, at));
  return on_axis;
}

void writeEnsembleProfiles(const std::filesystem::path& folder, const std::vector<Replica>& replicas) {
  std::vector<std::vector<NamedValues>> groups;
  for (const auto& r : replicas) groups.push_back(readGroup(r.folder / "profiles.h5", "/profiles"));
  const std::vector<double> axis = readDoubles(replicas.front().folder / "profiles.h5", "/profiles/z");
  OutputStore store(folder / "profiles.h5");
  for (const auto& first : groups.front()) {
    if (first.values.size() != axis.size()) continue;
    if (first.name == "z") {
      store.writeDoubles("/profiles/z", axis, first.unit);
      continue;
    }
    const bool of_grains = std::find(std::begin(kGrainAverages), std::end(kGrainAverages), first.name) !=
                           std::end(kGrainAverages);
    std::vector<std::vector<double>> profiles, weights;
    for (const auto& group : groups) {
      auto profile = profileOn(group, first.name, axis);
      if (profile.empty()) continue;
      profiles.push_back(std::move(profile));
      weights.push_back(of_grains ? profileOn(group, "phi", axis) : std::vector<double>(axis.size(), 1.0));
    }
    std::vector<double> average(axis.size()), error(axis.size());
    for (std::size_t i = 0; i < axis.size(); ++i) {
      std::vector<double> at_z;
      double weighted = 0.0, weight = 0.0;
      for (std::size_t k = 0; k < profiles.size(); ++k) {
        if (weights[k].empty() || weights[k][i] <= 0.0) continue;  // no grain of this replica ever here
        at_z.push_back(profiles[k][i]);
        weighted += weights[k][i] * profiles[k][i];
        weight += weights[k][i];
      }
      average[i] = weight > 0.0 ? weighted / weight : 0.0;
      error[i] = standardError(at_z);
    }
    store.writeDoubles("/profiles/" + first.name, average, first.unit);
    store.writeDoubles("/profiles_stderr/" + first.name, error, first.unit);
  }
  const auto first_file = replicas.front().folder / "profiles.h5";
  for (const char* meta : {"workflow", "version", "git_revision"})
    store.writeString(std::string("/meta/") + meta, readString(first_file, std::string("/meta/") + meta));
  store.writeInt("/meta/seed", static_cast<std::int64_t>(replicas.front().seed));
  store.writeInt("/meta/replicas", static_cast<std::int64_t>(replicas.size()));
  nlohmann::json seeds = nlohmann::json::array();
  for (const auto& r : replicas) seeds.push_back(r.seed);
  store.writeString("/meta/seeds", seeds.dump());
  store.publish();
}

}  // namespace

std::filesystem::path replicaFolder(const std::filesystem::path& folder, std::uint64_t seed) {
  return folder / "replicas" / fmt::format("seed{}", seed);
}

bool declaresSeed(const Workflow& workflow) {
  const auto names = workflow.parameterNames();
  return std::find(names.begin(), names.end(), "seed") != names.end();
}

std::vector<std::uint64_t> replicaSeeds(std::uint64_t first_seed, int replicas) {
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < replicas; ++k) seeds.push_back(first_seed + static_cast<std::uint64_t>(k));
  return seeds;
}

nlohmann::json writeEnsemble(const std::filesystem::path& folder, const std::vector<std::uint64_t>& seeds) {
  std::vector<Replica> replicas;
  std::vector<std::string> unfinished;
  for (const auto seed : seeds) {
    replicas.push_back({seed, replicaFolder(folder, seed), readRunSummary(replicaFolder(folder, seed))});
    if (!replicas.back().completed()) unfinished.push_back(fmt::format("seed {}", seed));
  }
  nlohmann::json summary;
  if (unfinished.empty()) {
    summary = ensembleSummary(replicas);
    writeEnsembleProfiles(folder, replicas);
  } else {
    summary = {{"status", "failed"},
               {"message", fmt::format("replicas without results: {}", fmt::join(unfinished, ", "))},
               {"replicas", replicas.size()},
               {"replica_results", nlohmann::json::array()}};
    for (const auto& r : replicas) summary["replica_results"].push_back(replicaResult(r));
  }
  std::filesystem::create_directories(folder);
  writeJsonAtomically(folder / "summary.json", summary);
  return summary;
}

}  // namespace bedload::app
