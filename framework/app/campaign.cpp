#include "campaign.hpp"

#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <fstream>
#include <iostream>

#include "bedload/core/diagnostics.hpp"
#include "bedload/core/logging.hpp"
#include "bedload/io/output_store.hpp"
#include "campaign_estimate.hpp"
#include "campaign_mpi.hpp"
#include "campaign_slurm.hpp"
#include "campaign_spec.hpp"
#include "case_pool.hpp"
#include "commands.hpp"
#include "ensemble.hpp"

namespace bedload::app {

namespace {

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

class CampaignRunner {
 public:
  CampaignRunner(CampaignSpec spec, std::filesystem::path out, int threads)
      : spec_(std::move(spec)), out_(std::move(out)), slots_(std::max(1, threads / spec_.threads_per_case)),
        cases_(casesOf(spec_)), log_(componentLogger("bedload.campaign")) {}

  // Runs the unfinished cases (spread over the ranks of `mpi` when given), then the analysis and table.
  int run(const MpiSession* mpi) {
    checkCases(spec_, cases_);
    runs_ = runsOf(spec_, cases_);
    std::filesystem::create_directories(out_ / "cases");
    std::vector<std::size_t> pending;
    for (std::size_t k = 0; k < runs_.size(); ++k)
      if (runStatus(out_ / runs_[k].folder) != "completed") pending.push_back(k);
    const int ranks = mpi != nullptr ? mpi->size() : 1;
    const bool coordinator = mpi == nullptr || mpi->rank() == 0;
    if (coordinator)
      log_->info("campaign '{}': {} cases{}, {} finished already, {} to run, {} at a time{}", spec_.name,
                 cases_.size(), spec_.replicas > 1 ? fmt::format(" x {} replicas = {} runs", spec_.replicas, runs_.size()) : "",
                 runs_.size() - pending.size(), pending.size(), slots_ * ranks,
                 ranks > 1 ? fmt::format(" ({} ranks x {})", ranks, slots_) : "");
    const auto source = caseSource(mpi, std::move(pending));
    runCases(*source, {[this](std::size_t k) { return start(k); },
                       [this](std::size_t k, int status) { return outcome(k, status); }},
             slots_);
    if (!coordinator) return kSuccess;
    return collect();
  }

  // The analysis and table of the cases finished so far (`--collect`, and the end of a run).
  int collect() {
    writeEnsembles();
    analyse();
    if (campaignStopSignal() != 0) {
      log_->warn("stopped by signal {}; run the campaign again to finish the remaining cases", campaignStopSignal());
      return kOtherError;
    }
    return kSuccess;
  }

 private:
  std::unique_ptr<CaseSource> caseSource([[maybe_unused]] const MpiSession* mpi, std::vector<std::size_t> pending) {
    const auto started = [this](std::size_t k, int rank, const std::string&) {
      const bool resuming = std::filesystem::exists(out_ / runs_[k].folder / "checkpoint.h5");
      log_->info("case {}: {}{}", runs_[k].label, resuming ? "resumed from its checkpoint" : "started", onRank(rank));
    };
    const auto finished = [this](std::size_t k, int rank, const std::string& outcome) {
      if (outcome != "completed" && outcome != "interrupted") log_->warn("case {}: {}{}", runs_[k].label, outcome, onRank(rank));
      else log_->info("case {}: {}{}", runs_[k].label, outcome, onRank(rank));
    };
#ifdef BEDLOAD_HAVE_MPI
    if (mpi != nullptr && mpi->size() > 1) return mpiCaseSource(*mpi, std::move(pending), started, finished);
#endif
    return std::make_unique<LocalCaseSource>(
        std::move(pending), [started](std::size_t k, const std::string&) { started(k, -1, ""); },
        [finished](std::size_t k, const std::string& outcome) { finished(k, -1, outcome); });
  }

  static std::string onRank(int rank) { return rank < 0 ? "" : " on rank " + std::to_string(rank); }

  // The log of a run, next to its folder (for a case without replicas, its case's log).
  std::filesystem::path runLog(const CaseRun& run) const { return out_ / (run.folder.string() + ".out"); }
  std::filesystem::path caseLog(const std::string& name) const { return out_ / "cases" / (name + ".out"); }

  pid_t start(std::size_t k) const {
    const CaseRun& run = runs_[k];
    std::filesystem::create_directories((out_ / run.folder).parent_path());
    std::vector<std::string> arguments = {"run", spec_.workflow.string(), "--out", (out_ / run.folder).string(),
                                          "--threads", std::to_string(spec_.threads_per_case)};
    for (const auto& word : resumeArguments(spec_)) arguments.push_back(word);
    for (const auto& set : run.sets) arguments.insert(arguments.end(), {"--set", set});
    return launchProcess(bedloadProgram(), arguments, runLog(run));
  }

  std::string outcome(std::size_t k, int wait_status) const {
    return runOutcome(out_ / runs_[k].folder, runLog(runs_[k]), wait_status);
  }

  // Each case's ensemble from its replicas (with `replicas: K`), whatever of them has finished.
  void writeEnsembles() const {
    for (const auto& c : cases_) {
      const auto seeds = caseSeeds(spec_, c);
      if (seeds.empty()) continue;
      const auto summary = writeEnsemble(caseFolder(out_, c.name), seeds);
      if (summary.value("status", "") != "completed")
        log_->warn("case {}: {}", c.name, summary.value("message", std::string("ensemble incomplete")));
    }
  }

  // Compares each finished mixture with its reference and writes the table.
  void analyse() {
    const auto workflow = out_ / "additional_transport.yaml";
    std::ofstream(workflow) << kAnalysisWorkflow;
    std::vector<CaseOutcome> outcomes;
    for (const auto& c : cases_) {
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
    CaseOutcome o{c.name, c.theta, c.n_large_layers, 0.0, "completed", "", readRunSummary(caseFolder(out_, c.name)),
                  readRunSummary(caseFolder(out_, c.reference)), nullptr};
    if (o.mixture.is_object() && o.mixture.contains("d_small"))
      o.size_ratio = o.mixture["d_large"].get<double>() / o.mixture["d_small"].get<double>();
    for (const auto& [name, summary] : {std::pair{c.name, &o.mixture}, std::pair{c.reference, &o.reference}}) {
      if (summary->is_object() && summary->value("status", "") == "completed") continue;
      o.status = "failed";
      o.message = name + ": " + (summary->is_object() ? summary->value("message", std::string("did not complete"))
                                                       : lastLine(caseLog(name)));
      return o;
    }
    const auto folder = out_ / "analysis" / c.name;
    std::filesystem::create_directories(folder.parent_path());
    int status = 0;
    waitpid(launchProcess(bedloadProgram(), {"run", workflow.string(), "--out", folder.string(), "--set",
                    "mixture_run=" + caseFolder(out_, c.name).string(), "--set",
                    "reference_run=" + caseFolder(out_, c.reference).string()},
                   folder.string() + ".out"),
            &status, 0);
    o.analysis = readRunSummary(folder);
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
    store.publish();
  }

  CampaignSpec spec_;
  std::filesystem::path out_;
  int slots_;
  std::vector<CaseSpec> cases_;
  std::vector<CaseRun> runs_;
  std::shared_ptr<spdlog::logger> log_;
};

}  // namespace

int campaignCommand(const CampaignArguments& arguments) {
  std::optional<MpiSession> mpi;
  bool speaks = true;  // only rank 0 prints problems that every rank finds
  try {
    if (launchedWithManyRanks()) {
      mpi.emplace();
      speaks = mpi->rank() == 0;
    }
    CampaignSpec spec = readCampaign(arguments.file, arguments.overrides);
    const auto out = campaignFolder(spec, arguments.out_dir);
    if (!arguments.slurm_dir.empty()) return emitSlurm(spec, arguments, out);
    if (arguments.estimate) return estimateCampaign(spec, out, arguments.threads);
    std::optional<ProcessLock> lock;  // the ranks of one campaign share it: rank 0 holds it
    if (speaks) lock.emplace(lockFolder(out, "bedload campaign " + arguments.file.string()));
    CampaignRunner runner(std::move(spec), out, arguments.threads);
    if (arguments.collect) return runner.collect();
    installCampaignStopHandlers();
    return runner.run(mpi ? &*mpi : nullptr);
  } catch (const InputError& e) {
    if (speaks) std::cerr << e.what() << '\n' << e.diagnostics().size() << " problem(s) found; nothing was run.\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    if (speaks) std::cerr << "error: " << e.what() << '\n';
    return kOtherError;
  }
}

}  // namespace bedload::app
