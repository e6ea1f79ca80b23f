#include "campaign_slurm.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>

#include "bedload/workflow/workflow.hpp"
#include "case_pool.hpp"
#include "commands.hpp"

namespace bedload::app {

namespace {

// A word for bash, in single quotes.
std::string quoted(const std::string& word) {
  std::string text = "'";
  for (const char c : word) text += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return text + "'";
}

bool isComponentSetting(const std::string& set) { return set.substr(0, set.find('=')).find('.') != std::string::npos; }

// The name of a run's workflow file: its folder under cases/, "/" replaced by "_".
std::string runFileName(const CaseRun& run) {
  std::string name = run.folder.lexically_relative("cases").string();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

// DIR/cases/<run>.yaml: the campaign's workflow with the run's parameter values as defaults.
void writeCaseWorkflow(const CampaignSpec& spec, const CaseRun& run, const std::filesystem::path& file) {
  Registry registry = builtinRegistry();
  const Workflow workflow = loadWithSets(spec.workflow, run.sets, registry);
  YAML::Emitter yaml;
  yaml << YAML::Comment(fmt::format("case {} of campaign {} (bedload campaign --emit-slurm)", run.label, spec.name))
       << YAML::Newline << YAML::BeginMap << YAML::Key << "format" << YAML::Value << kWorkflowFormat << YAML::Key
       << "extends" << YAML::Value << std::filesystem::absolute(spec.workflow).lexically_normal().string() << YAML::Key
       << "name" << YAML::Value << spec.name + "_" + runFileName(run) << YAML::Key << "description" << YAML::Value
       << fmt::format("{} with the values of case {}", workflow.description, run.label) << YAML::Key << "parameters"
       << YAML::Value << YAML::BeginMap;
  for (const auto& parameter : workflow.parameters) {
    if (!parameter.overridden) continue;
    yaml << YAML::Key << parameter.name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "default"
         << YAML::Value << parameter.value << YAML::Key << "unit" << YAML::Value << parameter.unit << YAML::Key << "doc"
         << YAML::Value << parameter.doc << YAML::EndMap;
  }
  yaml << YAML::EndMap << YAML::EndMap;
  std::ofstream(file) << yaml.c_str() << '\n';
}

std::string arrayScript(const CampaignSpec& spec, const std::vector<CaseRun>& runs, const std::filesystem::path& dir,
                        const std::filesystem::path& out, const std::filesystem::path& program) {
  std::string script = fmt::format(
      "#!/bin/bash\n"
      "# SLURM job array of campaign '{0}': one task per run of a case ({1} runs), written by\n"
      "#   bedload campaign ... --emit-slurm {2}\n"
      "# Submit with {2}/submit.sh (the array, then the table once it has ended),\n"
      "# or `sbatch {2}/campaign.slurm` alone. Resubmitting is safe: a completed\n"
      "# case exits at once, an unfinished one continues from its checkpoint.\n"
      "#SBATCH --job-name=bedload-{0}\n"
      "#SBATCH --array=0-{3}\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task={4}\n"
      "#SBATCH --output={2}/logs/%x-%a.out\n"
      "#SBATCH --signal=B:TERM@120\n"
      "# SIGTERM 120 s before the time limit: the case writes a checkpoint and stops.\n"
      "# Add what your cluster needs, e.g. #SBATCH --partition=... --time=2-00:00:00\n"
      "set -euo pipefail\n"
      "bedload={5}\n"
      "out={6}\n"
      "workflows={7}\n"
      "case \"${{SLURM_ARRAY_TASK_ID:?run this as a SLURM array task, or set SLURM_ARRAY_TASK_ID}}\" in\n",
      spec.name, runs.size(), dir.string(), runs.size() - 1, spec.threads_per_case, quoted(program.string()),
      quoted(out.string()), quoted((dir / "cases").string()));
  for (std::size_t k = 0; k < runs.size(); ++k) {
    std::string sets;
    for (const auto& set : runs[k].sets)
      if (isComponentSetting(set)) sets += " --set " + quoted(set);
    script += fmt::format("  {}) name={}; folder={}; sets=({}) ;;\n", k, quoted(runFileName(runs[k])),
                          quoted(runs[k].folder.string()), sets);
  }
  std::string resume;
  for (const auto& word : resumeArguments(spec)) resume += " " + word;
  script += fmt::format(
      "  *) echo \"task $SLURM_ARRAY_TASK_ID: the campaign has {} runs (0 to {})\" >&2; exit 2 ;;\n"
      "esac\n"
      "mkdir -p \"$(dirname \"$out/$folder\")\"\n"
      "exec \"$bedload\" run \"$workflows/$name.yaml\" --out \"$out/$folder\" "
      "--threads \"${{SLURM_CPUS_PER_TASK:-{}}}\"{} \"${{sets[@]}}\"\n",
      runs.size(), runs.size() - 1, spec.threads_per_case, resume);
  return script;
}

std::string collectScript(const CampaignSpec& spec, const CampaignArguments& arguments,
                          const std::filesystem::path& dir, const std::filesystem::path& out,
                          const std::filesystem::path& program) {
  std::string sets;
  for (const auto& set : arguments.overrides) sets += " --set " + quoted(set);
  return fmt::format(
      "#!/bin/bash\n"
      "# The table of campaign '{0}' from its finished cases (after {1}/campaign.slurm).\n"
      "#SBATCH --job-name=bedload-{0}-table\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --output={1}/logs/%x.out\n"
      "set -euo pipefail\n"
      "exec {2} campaign {3} --out {4} --collect{5}\n",
      spec.name, dir.string(), quoted(program.string()),
      quoted(std::filesystem::absolute(arguments.file).lexically_normal().string()), quoted(out.string()), sets);
}

constexpr const char* kSubmitScript =
    "#!/bin/bash\n"
    "# Submits the campaign's job array, then the table once every task has ended.\n"
    "set -euo pipefail\n"
    "here=\"$(cd \"$(dirname \"${BASH_SOURCE[0]}\")\" && pwd)\"\n"
    "array=$(sbatch --parsable \"$here/campaign.slurm\")\n"
    "table=$(sbatch --parsable --dependency=afterany:\"${array%%;*}\" \"$here/collect.slurm\")\n"
    "echo \"job array $array (one task per case), then job $table (the table)\"\n";

void writeScript(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  std::filesystem::permissions(file, std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec,
                               std::filesystem::perm_options::add);
}

}  // namespace

int emitSlurm(const CampaignSpec& spec, const CampaignArguments& arguments, const std::filesystem::path& out) {
  const auto cases = casesOf(spec);
  checkCases(spec, cases);
  const auto runs = runsOf(spec, cases);
  const auto dir = std::filesystem::absolute(arguments.slurm_dir).lexically_normal();
  const auto out_dir = std::filesystem::absolute(out).lexically_normal();
  const auto program = bedloadProgram();
  std::filesystem::create_directories(dir / "cases");
  std::filesystem::create_directories(dir / "logs");
  for (const auto& run : runs) writeCaseWorkflow(spec, run, dir / "cases" / (runFileName(run) + ".yaml"));
  writeScript(dir / "campaign.slurm", arrayScript(spec, runs, dir, out_dir, program));
  writeScript(dir / "collect.slurm", collectScript(spec, arguments, dir, out_dir, program));
  writeScript(dir / "submit.sh", kSubmitScript);
  fmt::print("wrote a job array of {} runs ({}), their workflows ({}) and the table job ({})\n"
             "submit with: bash {}; results in {}\n",
             runs.size(), (dir / "campaign.slurm").string(), (dir / "cases").string(),
             (dir / "collect.slurm").string(), (dir / "submit.sh").string(), out_dir.string());
  return kSuccess;
}

}  // namespace bedload::app
