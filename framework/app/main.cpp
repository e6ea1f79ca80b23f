// bedload: declare a coupled fluid-DEM experiment in YAML and run it.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bedload/io/output_store.hpp"

#include "bedload/version.hpp"
#include "campaign.hpp"
#include "commands.hpp"

namespace {

// A finite number above 0 (CLI11's PositiveNumber lets nan and inf through, and
// prints its range with 309 digits): `what` says what the number is.
CLI::Validator finitePositive(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || !(value > 0.0))
          return "expected " + what + ", a finite number > 0, got '" + text + "'";
        return {};
      },
      "NUMBER > 0");
}

void addRunOptions(CLI::App& command, bedload::app::RunArguments& arguments) {
  command.add_option("workflow", arguments.workflow, "workflow YAML file")->required()->check(CLI::ExistingFile);
  command.add_option("--set", arguments.overrides,
                     "override a workflow parameter (NAME=VALUE) or a component parameter (COMPONENT.PARAM=VALUE)");
  command.add_option("--max-memory", arguments.max_memory_gb,
                     "refuse a scene whose estimated memory exceeds this many GB (default: the machine's memory)")
      ->check(finitePositive("a memory in GB"));
}

// The exit code; after an HDF5 file failed to close (a full disk), the process ends
// here without HDF5's exit handler, which would crash closing it again.
int finish(int code) {
  if (!bedload::hdf5CloseFailed()) return code;
  spdlog::shutdown();
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"bedload: coupled fluid-DEM simulation of bedload transport"};
  cli.set_version_flag("--version", std::string("bedload ") + bedload::kVersion + " (" + bedload::gitRevision() + ")");
  cli.require_subcommand(1);

  bedload::app::RunArguments run_arguments;
  auto* run = cli.add_subcommand("run", "run a workflow");
  addRunOptions(*run, run_arguments);
  run->add_option("--out", run_arguments.out_dir, "run folder (default runs/<workflow name>/)");
  run->add_option("--threads", run_arguments.threads, "threads to use")->check(CLI::Range(1, 1024));
  run->add_option("--until", run_arguments.until, "stop at this simulated time (s)")
      ->check(finitePositive("a simulated time in s"));
  run->add_option("--checkpoint-every", run_arguments.checkpoint_every,
                  "write checkpoint.h5 every this many simulated seconds (also written at the end and on SIGINT/SIGTERM/"
                  "SIGHUP/SIGUSR1)")
      ->check(finitePositive("a simulated time in s"));
  auto* restart = run->add_option("--restart", run_arguments.restart, "continue from a checkpoint: a run folder or a checkpoint file")
      ->check(CLI::ExistingPath);
  auto* resume = run->add_flag("--resume", run_arguments.resume,
                               "continue the run in --out from its checkpoint if it can, leave it if completed, else start afresh")
                      ->excludes(restart);
  run->add_option("--branch-from", run_arguments.branch_from,
                  "start a new run in --out from a checkpoint's state (a run folder or a checkpoint file): the same "
                  "workflow with another time step or averaging start; time goes on from the checkpoint's")
      ->check(CLI::ExistingPath)
      ->excludes(restart)
      ->excludes(resume);
  run->add_option("--replicas", run_arguments.replicas,
                  "run K beds (seeds seed ... seed + K - 1) in OUT/replicas/ and write their ensemble to OUT: "
                  "Q_s* and profiles averaged, the standard error between replicas, each replica's result")
      ->check(CLI::Range(1, 10000))
      ->excludes(restart)
      ->excludes("--branch-from");

  bedload::app::RunArguments check_arguments;
  auto* check = cli.add_subcommand("check", "validate a workflow without running it (exit 0 valid, 2 invalid)");
  addRunOptions(*check, check_arguments);
  check->add_flag("--data-flow", check_arguments.data_flow,
                  "print the data flow: per schedule entry, what each node reads, modifies, adds to and writes");

  bool as_json = false;
  auto* plugins = cli.add_subcommand("plugins", "list the component types of every plugin found");
  plugins->add_flag("--json", as_json, "print JSON");
  std::filesystem::path markdown_dir;
  plugins->add_option("--markdown", markdown_dir,
                      "rewrite the generated parameter tables of DIR/<plugin>/README.md (e.g. --markdown plugins)");

  std::filesystem::path schema_dir;
  auto* schema = cli.add_subcommand("schema", "write the JSON Schemas of the workflow format and every type");
  schema->add_option("--out", schema_dir, "folder to write to")->required();

  bedload::app::CampaignArguments campaign_arguments;
  auto* campaign = cli.add_subcommand("campaign", "run a sweep of cases, their references and analysis (resumable)");
  campaign->add_option("campaign", campaign_arguments.file, "campaign YAML file")->required()->check(CLI::ExistingFile);
  campaign->add_option("--set", campaign_arguments.overrides, "override NAME=VALUE (or COMPONENT.PARAM=VALUE) in every case");
  campaign->add_option("--out", campaign_arguments.out_dir, "campaign folder (default runs/<campaign name>/)");
  campaign->add_option("--threads", campaign_arguments.threads, "thread budget shared by the cases (of each rank under mpirun)")
      ->check(CLI::Range(1, 1024));
  auto* emit_slurm = campaign->add_option("--emit-slurm", campaign_arguments.slurm_dir,
                                          "write a SLURM job array (one task per case) and the case workflows to DIR; run nothing");
  auto* collect = campaign->add_flag("--collect", campaign_arguments.collect,
                                     "analyse the cases finished so far and write the table; run nothing")
                      ->excludes(emit_slurm);
  campaign->add_flag("--estimate", campaign_arguments.estimate,
                     "print what the runs still to do will cost (core-hours, wall hours on --threads); run nothing")
      ->excludes(emit_slurm)
      ->excludes(collect);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : bedload::app::kInvalidInput;
  }
  if (*run) return finish(bedload::app::runCommand(run_arguments));
  if (*check) return bedload::app::checkCommand(check_arguments);
  if (*plugins) return bedload::app::pluginsCommand(as_json, markdown_dir);
  if (*campaign) return finish(bedload::app::campaignCommand(campaign_arguments));
  return bedload::app::schemaCommand(schema_dir);
}
