#include "campaign.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cerrno>
#include <iostream>
#include <csignal>
#include <fstream>
#include <map>

#include "bedload/core/logging.hpp"
#include "bedload/io/output_store.hpp"
#include "bedload/workflow/workflow.hpp"
#include "bedload/workflow/yaml_values.hpp"
#include "campaign_table.hpp"
#include "commands.hpp"

namespace bedload::app {

namespace {

constexpr const char* kCampaignFormat = "bedload-campaign/1";
const std::vector<std::string> kCampaignKeys = {"format", "name", "workflow", "set", "grid", "size_ratio",
                                                "reference", "threads_per_case", "regimes"};

// The comparison of a mixture with its reference (post_predictive_model's additional_transport).
constexpr const char* kAnalysisWorkflow = R"(format: bedload-workflow/1
name: additional_transport
parameters:
  mixture_run: {default: mixture, doc: run folder of the bidisperse run}
  reference_run: {default: reference, doc: run folder of the monodisperse reference}
plugins: [post_predictive_model]
components:
  compare:
    kind: post_processor
    type: additional_transport
    params: {mixture_run: "${mixture_run}", reference_run: "${reference_run}"}
schedule:
  - {at: start, run: [compare]}
run: {time_step: 1.0, end_time: 1.0, seed: 0}
)";

std::atomic<int> g_campaign_stop{0};
void onStopSignal(int signal) { g_campaign_stop = signal; }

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
  int threads_per_case = 1;
  RegimeThresholds thresholds;
};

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
    for (const auto& item : root)
      if (std::find(kCampaignKeys.begin(), kCampaignKeys.end(), item.first.Scalar()) == kCampaignKeys.end())
        error(item.first, item.first.Scalar(), "unknown key" + didYouMean(item.first.Scalar(), kCampaignKeys) +
                                                   "; valid keys: " + joinNames(kCampaignKeys));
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

  void readGrid(const YAML::Node& node, CampaignSpec& spec) {
    if (!node) return;
    spec.thetas = numbers(node["theta"], "grid.theta");
    spec.layers = numbers(node["n_large_layers"], "grid.n_large_layers");
  }

  void readSizeRatio(const YAML::Node& node, CampaignSpec& spec) {
    if (!node) return;
    spec.size_theta = number(node["theta"], "size_ratio.theta", 0.0);
    spec.size_layers = number(node["n_large_layers"], "size_ratio.n_large_layers", 0.0);
    spec.small_diameters = numbers(node["d_small"], "size_ratio.d_small");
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

std::string numberText(double value) { return fmt::format("{:g}", value); }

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
  for (const double d_small : spec.small_diameters)
    add("ds" + numberText(d_small) + "_theta" + numberText(spec.size_theta) + "_nl" + numberText(spec.size_layers),
        {"theta=" + numberText(spec.size_theta), "n_large_layers=" + numberText(spec.size_layers),
         "d_small=" + numberText(d_small)},
        spec.size_theta, spec.size_layers);
  return cases;
}

// Every case passes `bedload check` before any runs.
void checkCases(const CampaignSpec& spec, const std::vector<CaseSpec>& cases) {
  std::vector<Diagnostic> problems;
  for (const auto& c : cases) {
    try {
      Diagnostics diagnostics;
      const auto overrides = parseOverrides(c.sets, diagnostics);
      diagnostics.throwIfAny();
      Registry registry = builtinRegistry();
      loadWorkflow(spec.workflow, overrides, registry);
    } catch (const InputError& e) {
      for (auto d : e.diagnostics()) {
        d.message = "case " + c.name + ": " + d.message;
        problems.push_back(d);
      }
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

nlohmann::json readSummary(const std::filesystem::path& folder) {
  std::ifstream in(folder / "summary.json");
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

bool completed(const std::filesystem::path& folder) {
  const auto summary = readSummary(folder);
  return summary.is_object() && summary.value("status", "") == "completed";
}

std::string lastLine(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Runs `bedload ARGS` as a child process with its output in `log`; returns its pid.
pid_t launch(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  std::vector<std::string> words = {self.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start a case: fork failed");
  if (pid == 0) {
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) {
      dup2(out, 1);
      dup2(out, 2);
    }
    std::vector<char*> argv;
    for (auto& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

class CampaignRunner {
 public:
  CampaignRunner(CampaignSpec spec, std::filesystem::path out, int threads)
      : spec_(std::move(spec)), out_(std::move(out)), parallel_(std::max(1, threads / spec_.threads_per_case)),
        log_(componentLogger("bedload.campaign")) {}

  int run() {
    const auto cases = casesOf(spec_);
    checkCases(spec_, cases);
    std::filesystem::create_directories(out_ / "cases");
    std::vector<const CaseSpec*> pending;
    for (const auto& c : cases)
      if (!completed(caseFolder(c.name))) pending.push_back(&c);
    log_->info("campaign '{}': {} cases, {} finished already, {} to run, {} at a time", spec_.name, cases.size(),
               cases.size() - pending.size(), pending.size(), parallel_);
    runAll(pending);
    analyse(cases);
    if (g_campaign_stop != 0) {
      log_->warn("stopped by signal {}; run the campaign again to finish the remaining cases", g_campaign_stop.load());
      return kOtherError;
    }
    return kSuccess;
  }

 private:
  std::filesystem::path caseFolder(const std::string& name) const { return out_ / "cases" / name; }

  std::vector<std::string> runArguments(const CaseSpec& c) const {
    std::vector<std::string> arguments = {"run", spec_.workflow.string(), "--out", caseFolder(c.name).string(),
                                          "--threads", std::to_string(spec_.threads_per_case)};
    for (const auto& set : c.sets) arguments.insert(arguments.end(), {"--set", set});
    return arguments;
  }

  void runAll(const std::vector<const CaseSpec*>& pending) {
    std::map<pid_t, const CaseSpec*> running;
    std::size_t next = 0;
    while ((next < pending.size() && g_campaign_stop == 0) || !running.empty()) {
      while (running.size() < static_cast<std::size_t>(parallel_) && next < pending.size() && g_campaign_stop == 0) {
        const CaseSpec& c = *pending[next++];
        log_->info("case {}: started", c.name);
        running[launch(runArguments(c), out_ / "cases" / (c.name + ".out"))] = &c;
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0 && errno == EINTR) {
        for (const auto& [child, unused] : running) kill(child, SIGTERM);  // they stop cleanly, outputs kept
        continue;
      }
      if (pid < 0) break;
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      report(*it->second, status);
      running.erase(it);
    }
  }

  void report(const CaseSpec& c, int status) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code == 0) log_->info("case {}: completed", c.name);
    else log_->warn("case {}: exit {}: {}", c.name, code, lastLine(out_ / "cases" / (c.name + ".out")));
  }

  // Compares each finished mixture with its reference and writes the table.
  void analyse(const std::vector<CaseSpec>& cases) {
    const auto workflow = out_ / "additional_transport.yaml";
    std::ofstream(workflow) << kAnalysisWorkflow;
    std::vector<CaseOutcome> outcomes;
    for (const auto& c : cases) {
      if (c.reference.empty()) continue;
      outcomes.push_back(outcome(c, workflow));
    }
    const CampaignTable table = buildTable(outcomes, spec_.thresholds);
    writeCsv(table, (out_ / "campaign.csv").string());
    writeHdf5(table);
    log_->info("table of {} cases: {} and {}", outcomes.size(), (out_ / "campaign.csv").string(),
               (out_ / "campaign.h5").string());
  }

  CaseOutcome outcome(const CaseSpec& c, const std::filesystem::path& workflow) const {
    CaseOutcome o{c.name, c.theta, c.n_large_layers, 0.0, "completed", "", readSummary(caseFolder(c.name)),
                  readSummary(caseFolder(c.reference)), nullptr};
    if (o.mixture.is_object() && o.mixture.contains("d_small"))
      o.size_ratio = o.mixture["d_large"].get<double>() / o.mixture["d_small"].get<double>();
    for (const auto& [name, summary] : {std::pair{c.name, &o.mixture}, std::pair{c.reference, &o.reference}}) {
      if (summary->is_object() && summary->value("status", "") == "completed") continue;
      o.status = "failed";
      o.message = name + ": " + (summary->is_object() ? summary->value("message", std::string("did not complete"))
                                                       : lastLine(out_ / "cases" / (name + ".out")));
      return o;
    }
    const auto folder = out_ / "analysis" / c.name;
    std::filesystem::create_directories(folder.parent_path());
    int status = 0;
    waitpid(launch({"run", workflow.string(), "--out", folder.string(), "--set",
                    "mixture_run=" + caseFolder(c.name).string(), "--set",
                    "reference_run=" + caseFolder(c.reference).string()},
                   folder.string() + ".out"),
            &status, 0);
    o.analysis = readSummary(folder);
    if (!o.analysis.is_object()) o.message = "analysis: " + lastLine(folder.string() + ".out");
    return o;
  }

  void writeHdf5(const CampaignTable& table) const {
    OutputStore store(out_ / "campaign.h5");
    for (std::size_t k = 0; k < table.numeric_columns.size(); ++k)
      store.writeDoubles("/campaign/" + table.numeric_columns[k], table.numbers[k]);
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t row = 0; row < table.names.size(); ++row)
      rows.push_back({{"case", table.names[row]}, {"status", table.statuses[row]}, {"regime", table.regimes[row]},
                      {"message", table.messages[row]}});
    store.writeString("/campaign/cases", rows.dump());
    store.flush();
  }

  CampaignSpec spec_;
  std::filesystem::path out_;
  int parallel_;
  std::shared_ptr<spdlog::logger> log_;
};

}  // namespace

int campaignCommand(const CampaignArguments& arguments) {
  try {
    CampaignSpec spec = SpecReader(arguments.file).read();
    spec.common_sets.insert(spec.common_sets.end(), arguments.overrides.begin(), arguments.overrides.end());
    const auto out = arguments.out_dir.empty() ? std::filesystem::path("runs") / spec.name : arguments.out_dir;
    struct sigaction action {};
    action.sa_handler = onStopSignal;  // no SA_RESTART: waitpid returns, and the cases are told to stop
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return CampaignRunner(std::move(spec), out, arguments.threads).run();
  } catch (const InputError& e) {
    std::cerr << e.what() << '\n' << e.diagnostics().size() << " problem(s) found; nothing was run.\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kOtherError;
  }
}

}  // namespace bedload::app
