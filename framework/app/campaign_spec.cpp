#include "campaign_spec.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "bedload/workflow/workflow.hpp"
#include "bedload/workflow/yaml_values.hpp"
#include "commands.hpp"
#include "ensemble.hpp"

namespace bedload::app {

namespace {

constexpr const char* kCampaignFormat = "bedload-campaign/1";
const std::vector<std::string> kCampaignKeys = {"format",    "name",      "workflow",         "set",
                                                "grid",      "size_ratio", "reference",       "threads_per_case",
                                                "replicas",  "checkpoint_every", "regimes"};

class SpecReader {
 public:
  SpecReader(const std::filesystem::path& file) : file_(file), name_(file.string()) {}

  CampaignSpec read() {
    YAML::Node root;
    try {
      root = YAML::LoadFile(file_.string());
    } catch (const YAML::Exception& e) {
      throw InputError({name_, e.mark.line + 1, e.mark.column + 1}, "", "YAML: " + e.msg);
    }
    if (!root.IsMap()) throw InputError({name_, 1, 1}, "", "a campaign must be a mapping");
    reportDuplicateKeys(root, name_, diagnostics_);
    checkKeys(root, "", kCampaignKeys);
    if (!root["format"] || root["format"].Scalar() != kCampaignFormat)
      error(root["format"] ? root["format"] : root, "format", std::string("expected ") + kCampaignFormat);
    CampaignSpec spec;
    spec.name = root["name"] ? root["name"].Scalar() : file_.stem().string();
    readWorkflow(root["workflow"], spec);
    spec.common_sets = settings(root["set"], "set");
    spec.reference_sets = settings(root["reference"], "reference");
    if (spec.reference_sets.empty()) spec.reference_sets = {"mixture=monodisperse"};
    readGrid(root["grid"], spec);
    readSizeRatio(root["size_ratio"], spec);
    if (root["threads_per_case"]) spec.threads_per_case = static_cast<int>(number(root["threads_per_case"], "threads_per_case", 1.0));
    if (root["replicas"]) readReplicas(root["replicas"], spec);
    if (root["checkpoint_every"]) spec.checkpoint_every = number(root["checkpoint_every"], "checkpoint_every", 1e-6);
    readThresholds(root["regimes"], spec.thresholds);
    diagnostics_.throwIfAny();
    return spec;
  }

 private:
  void error(const YAML::Node& node, const std::string& path, const std::string& message) {
    diagnostics_.add(locationOf(node, name_), path, message);
  }

  double number(const YAML::Node& node, const std::string& path, double minimum) {
    const auto value = scalarAsDouble(node);
    if (!value || *value < minimum) {
      error(node, path, fmt::format("expected a number >= {}, got {}", minimum, describeNode(node)));
      return minimum;
    }
    return *value;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& path) {
    std::vector<double> values;
    if (!node || !node.IsSequence() || node.size() == 0) {
      error(node ? node : YAML::Node(), path, "expected a non-empty list of numbers");
      return values;
    }
    for (std::size_t k = 0; k < node.size(); ++k) values.push_back(number(node[k], fmt::format("{}[{}]", path, k), 0.0));
    return values;
  }

  std::vector<std::string> settings(const YAML::Node& node, const std::string& path) {
    std::vector<std::string> sets;
    if (!node) return sets;
    if (!node.IsMap()) {
      error(node, path, "expected a mapping of NAME or COMPONENT.PARAM to values");
      return sets;
    }
    for (const auto& item : node)
      sets.push_back(item.first.Scalar() + "=" + (item.second.IsScalar() ? item.second.Scalar() : YAML::Dump(item.second)));
    return sets;
  }

  void readWorkflow(const YAML::Node& node, CampaignSpec& spec) {
    if (!node || !node.IsScalar()) {
      error(node ? node : YAML::Node(), "workflow", "expected the workflow file (relative to the campaign)");
      return;
    }
    spec.workflow = file_.parent_path() / node.Scalar();
    if (!std::filesystem::exists(spec.workflow)) error(node, "workflow", "no such file: " + spec.workflow.string());
  }

  // `replicas: K` needs a whole K >= 1 and, for K > 1, a workflow that declares the parameter `seed`.
  void readReplicas(const YAML::Node& node, CampaignSpec& spec) {
    const double value = number(node, "replicas", 1.0);
    if (value != std::floor(value)) error(node, "replicas", fmt::format("expected a whole number >= 1, got {}", describeNode(node)));
    spec.replicas = static_cast<int>(value);
    if (spec.replicas < 2 || spec.workflow.empty() || !std::filesystem::exists(spec.workflow)) return;
    try {
      Registry registry = builtinRegistry();
      const Workflow workflow = loadWithSets(spec.workflow, {}, registry);
      if (!declaresSeed(workflow))
        error(node, "replicas", "replicas differ by their seed, but " + spec.workflow.string() +
                                    " declares no parameter `seed` (add `seed: {default: 1}` to its parameters)");
    } catch (const InputError&) {
      // the workflow's own problems are reported for each case by checkCases
    }
  }

  void readGrid(const YAML::Node& node, CampaignSpec& spec) {
    if (!node) return;
    checkGridKeys(node);
    spec.thetas = numbers(node["theta"], "grid.theta");
    spec.layers = numbers(node["n_large_layers"], "grid.n_large_layers");
  }

  void readSizeRatio(const YAML::Node& node, CampaignSpec& spec) {
    if (!node) return;
    checkKeys(node, "size_ratio", {"theta", "n_large_layers", "d_small", "box_length"});
    spec.size_theta = number(node["theta"], "size_ratio.theta", 0.0);
    spec.size_layers = number(node["n_large_layers"], "size_ratio.n_large_layers", 0.0);
    spec.small_diameters = numbers(node["d_small"], "size_ratio.d_small");
    if (node["box_length"]) spec.size_box_length = positive(node["box_length"], "size_ratio.box_length");
  }

  // The grid sweeps theta and N_l (its cases pair with references by them); another key would be dropped.
  void checkGridKeys(const YAML::Node& node) {
    if (!node.IsMap()) return;  // reported by numbers()
    for (const auto& item : node) {
      const std::string key = item.first.Scalar();
      if (key == "theta" || key == "n_large_layers") continue;
      error(item.first, "grid." + key,
            "the grid sweeps theta and n_large_layers only; give a fixed value of " + key + " under `set:`, or run "
            "one campaign per value");
    }
  }

  // Every key of the mapping `node` (at `path`, "" for the file's top level) is one of `valid`.
  void checkKeys(const YAML::Node& node, const std::string& path, const std::vector<std::string>& valid) {
    if (!node.IsMap()) {
      error(node, path, "expected a mapping with keys " + joinNames(valid));
      return;
    }
    for (const auto& item : node)
      if (std::find(valid.begin(), valid.end(), item.first.Scalar()) == valid.end())
        error(item.first, path.empty() ? item.first.Scalar() : path + "." + item.first.Scalar(),
              "unknown key" + didYouMean(item.first.Scalar(), valid) + "; valid keys: " + joinNames(valid));
  }

  double positive(const YAML::Node& node, const std::string& path) {
    const auto value = scalarAsDouble(node);
    if (!value || !(*value > 0.0)) {
      error(node, path, fmt::format("expected a number > 0, got {}", describeNode(node)));
      return 1.0;
    }
    return *value;
  }

  void readThresholds(const YAML::Node& node, RegimeThresholds& thresholds) {
    if (!node) return;
    if (node["mixed_surface_below"]) thresholds.mixed_surface_below = number(node["mixed_surface_below"], "regimes.mixed_surface_below", 0.0);
    if (node["model_error_percent"]) thresholds.model_error_percent = number(node["model_error_percent"], "regimes.model_error_percent", 0.0);
    if (node["creeping_gap"]) thresholds.creeping_gap = number(node["creeping_gap"], "regimes.creeping_gap", 0.0);
  }

  std::filesystem::path file_;
  std::string name_;
  Diagnostics diagnostics_;
};

}  // namespace

CampaignSpec readCampaign(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  CampaignSpec spec = SpecReader(file).read();
  spec.common_sets.insert(spec.common_sets.end(), overrides.begin(), overrides.end());
  return spec;
}

std::filesystem::path campaignFolder(const CampaignSpec& spec, const std::filesystem::path& out_dir) {
  return out_dir.empty() ? std::filesystem::path("runs") / spec.name : out_dir;
}

bool isCampaignFile(const std::filesystem::path& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    return root.IsMap() && root["format"] && root["format"].IsScalar() && root["format"].Scalar() == kCampaignFormat;
  } catch (const YAML::Exception&) {
    return false;  // the workflow loader reports what is wrong with it
  }
}

namespace {
std::string numberText(double value) { return fmt::format("{:g}", value); }

}  // namespace

// The mixtures of the grid and of the size-ratio list, and one reference per distinct set of overrides.
std::vector<CaseSpec> casesOf(const CampaignSpec& spec) {
  std::vector<CaseSpec> cases;
  std::map<std::string, std::size_t> references;
  const auto add = [&](const std::string& name, std::vector<std::string> sets, double theta, double layers) {
    std::vector<std::string> reference_sets = spec.common_sets;
    for (const auto& set : sets)
      if (set.rfind("n_large_layers=", 0) != 0) reference_sets.push_back(set);
    reference_sets.insert(reference_sets.end(), spec.reference_sets.begin(), spec.reference_sets.end());
    std::string reference_name = "reference_theta" + numberText(theta);
    for (const auto& set : sets)
      if (set.rfind("d_small=", 0) == 0) reference_name += "_ds" + set.substr(8);
    if (!references.count(reference_name)) {
      references[reference_name] = cases.size();
      cases.push_back({reference_name, reference_sets, theta, layers, ""});
    }
    sets.insert(sets.begin(), spec.common_sets.begin(), spec.common_sets.end());
    cases.push_back({name, sets, theta, layers, reference_name});
  };
  for (const double theta : spec.thetas)
    for (const double layers : spec.layers)
      add("theta" + numberText(theta) + "_nl" + numberText(layers),
          {"theta=" + numberText(theta), "n_large_layers=" + numberText(layers)}, theta, layers);
  for (const double d_small : spec.small_diameters) {
    std::vector<std::string> sets = {"theta=" + numberText(spec.size_theta),
                                     "n_large_layers=" + numberText(spec.size_layers), "d_small=" + numberText(d_small)};
    // The same box in metres for every size ratio: the workflow's box is in small diameters.
    if (spec.size_box_length > 0.0) sets.push_back(fmt::format("domain_length={:.17g}", spec.size_box_length / d_small));
    add("ds" + numberText(d_small) + "_theta" + numberText(spec.size_theta) + "_nl" + numberText(spec.size_layers),
        sets, spec.size_theta, spec.size_layers);
  }
  return cases;
}

// Every case passes `bedload check` before any runs.
void checkCases(const CampaignSpec& spec, const std::vector<CaseSpec>& cases) {
  std::vector<Diagnostic> problems;
  for (const auto& c : cases) {
    try {
      Registry registry = builtinRegistry();
      loadWithSets(spec.workflow, c.sets, registry);
    } catch (const InputError& e) {
      for (auto d : e.diagnostics()) {
        d.message = "case " + c.name + ": " + d.message;
        problems.push_back(d);
      }
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

std::filesystem::path caseFolder(const std::filesystem::path& out, const std::string& case_name) {
  return out / "cases" / case_name;
}

std::vector<std::uint64_t> caseSeeds(const CampaignSpec& spec, const CaseSpec& c) {
  if (spec.replicas < 2) return {};
  Registry registry = builtinRegistry();
  return replicaSeeds(loadWithSets(spec.workflow, c.sets, registry).run.seed, spec.replicas);
}

std::vector<CaseRun> runsOf(const CampaignSpec& spec, const std::vector<CaseSpec>& cases) {
  std::vector<CaseRun> runs;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto seeds = caseSeeds(spec, cases[k]);
    if (seeds.empty()) runs.push_back({cases[k].name, caseFolder("", cases[k].name), cases[k].sets, k});
    for (const auto seed : seeds) {
      auto sets = cases[k].sets;
      sets.push_back(fmt::format("seed={}", seed));
      runs.push_back({fmt::format("{} seed {}", cases[k].name, seed), replicaFolder(caseFolder("", cases[k].name), seed),
                      std::move(sets), k});
    }
  }
  return runs;
}

std::vector<std::string> resumeArguments(const CampaignSpec& spec) {
  return {"--resume", "--checkpoint-every", fmt::format("{:g}", spec.checkpoint_every)};
}

}  // namespace bedload::app
