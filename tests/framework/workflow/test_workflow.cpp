// Workflow loading: envelope, parameters and --set overrides, graph checks
// (missing input, port type mismatch, unlagged cycle), schedule checks,
// time-step limits, and sub-cycled execution, in steps and in simulated time.
#include <gtest/gtest.h>

#include <fstream>

#include "bedload/data/time_series.hpp"
#include "bedload/runtime/simulation.hpp"
#include "bedload/workflow/workflow.hpp"
#include "support/temp_files.hpp"
#include "support/test_types.hpp"

namespace bedload {
namespace {

const std::string kHeader = "format: bedload-workflow/1\n";

const std::string kValid = kHeader + R"(parameters:
  start: {default: 5, doc: first value}
components:
  count: {kind: stage, type: counter, params: {start: "${start}", stable_step: 1.0e-3}}
  writer: {kind: post_processor, type: series_writer}
graph:
  - {from: count.count, to: writer.series}
schedule:
  - {every: 3, run: [count]}
  - {every: 1, run: [writer]}
run: {time_step: auto, end_time: 1.0e-3}
)";

class WorkflowTest : public ::testing::Test {
 protected:
  Workflow load(const std::string& text, const std::vector<std::string>& sets = {}) {
    Diagnostics diagnostics;
    const auto overrides = parseOverrides(sets, diagnostics);
    diagnostics.throwIfAny();
    registry_ = test::testRegistry();
    return loadWorkflow(dir_.write("w.yaml", text), overrides, registry_);
  }
  // The diagnostics that loading `text` must produce.
  std::vector<Diagnostic> problems(const std::string& text, const std::vector<std::string>& sets = {}) {
    try {
      load(text, sets);
    } catch (const InputError& e) {
      return e.diagnostics();
    }
    ADD_FAILURE() << "the workflow was accepted:\n" << text;
    return {};
  }
  static bool mentions(const std::vector<Diagnostic>& found, const std::string& text) {
    for (const auto& d : found)
      if (d.format().find(text) != std::string::npos) return true;
    return false;
  }
  static std::string all(const std::vector<Diagnostic>& found) {
    std::string text;
    for (const auto& d : found) text += d.format() + "\n";
    return text;
  }
  static std::string replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
  // The counter run every 2.5e-4 s of simulated time, in steps of 1e-4 s.
  static std::string timed() {
    return replace(replace(kValid, "every: 3, run: [count]", "every: 2.5e-4 s, run: [count]"), "time_step: auto",
                   "time_step: 1.0e-4");
  }

  test::TempDir dir_;
  Registry registry_;
};

TEST_F(WorkflowTest, ValidWorkflowResolvesParametersAndAutoStep) {
  const Workflow workflow = load(kValid);
  EXPECT_EQ(workflow.name, "w");
  EXPECT_EQ(workflow.find("count")->params.getInt("start"), 5);
  EXPECT_DOUBLE_EQ(workflow.run.time_step, 1.0e-3 / 10.0 / 3.0) << "recommended step / every";
  EXPECT_EQ(workflow.resolved()["components"]["count"]["params"]["mode"], "up") << "defaults are resolved";
}

TEST_F(WorkflowTest, SetOverridesWorkflowAndComponentParameters) {
  const Workflow workflow = load(kValid, {"start=7", "count.mode=down"});
  EXPECT_EQ(workflow.find("count")->params.getInt("start"), 7);
  EXPECT_EQ(workflow.find("count")->params.getString("mode"), "down");
  EXPECT_TRUE(workflow.resolved()["parameters"]["start"]["overridden"].get<bool>());
}

TEST_F(WorkflowTest, BadSetValuesAreReported) {
  EXPECT_TRUE(mentions(problems(kValid, {"start=abc"}), "expected a number like the default '5'"));
  EXPECT_TRUE(mentions(problems(kValid, {"strat=3"}), "did you mean 'start'?"));
  EXPECT_TRUE(mentions(problems(kValid, {"count.mode=sideways"}), "'sideways' is not a valid choice"));
  EXPECT_TRUE(mentions(problems(kValid, {"count.stabel_step=1"}), "did you mean 'stable_step'?"));
  EXPECT_TRUE(mentions(problems(kValid, {"start=2.5"}), "expected an integer, got '2.5' (from parameter 'start'"));
  Diagnostics diagnostics;
  parseOverrides({"novalue"}, diagnostics);
  EXPECT_FALSE(diagnostics.empty());
}

TEST_F(WorkflowTest, ArithmeticOnParametersFollowsPrecedence) {
  const std::string text = replace(replace(kValid, "end_time: 1.0e-3", R"(end_time: "${(start + 3) * 1.0e-3 / 4 - -2e-3}")"),
                                   "start: \"${start}\"", "start: \"${start * 2 - 1}\"");
  const Workflow workflow = load(text, {"start=9"});
  EXPECT_DOUBLE_EQ(workflow.run.end_time, 12 * 1.0e-3 / 4 + 2e-3) << "(9 + 3) 1e-3 / 4 + 2e-3";
  EXPECT_EQ(workflow.find("count")->params.getInt("start"), 17) << "an integer parameter from an expression";
  EXPECT_TRUE(mentions(problems(replace(kValid, "end_time: 1.0e-3", R"(end_time: "${start / (start - 5)}")")),
                       "division by zero"));
}

TEST_F(WorkflowTest, ExtendsChangesOnlyParameterDefaults) {
  dir_.write("base.yaml", kValid);
  const Workflow workflow = load(kHeader + "extends: base.yaml\nname: derived\nparameters:\n  start: {default: 11}\n");
  EXPECT_EQ(workflow.name, "derived");
  EXPECT_EQ(workflow.find("count")->params.getInt("start"), 11);
  EXPECT_EQ(workflow.components.size(), 2u) << "the base's components";
  EXPECT_TRUE(mentions(problems(kHeader + "extends: base.yaml\nparameters:\n  strat: {default: 1}\n"), "did you mean 'start'"));
  EXPECT_TRUE(mentions(problems(kHeader + "extends: missing.yaml\n"), "is not a readable file"));
}

// A campaign's case files extend the campaign's workflow, which may itself extend another.
TEST_F(WorkflowTest, ExtendsChainsApplyTheNearestDefault) {
  dir_.write("base.yaml", kValid);
  std::filesystem::create_directories(dir_.path() / "cases");
  dir_.write("middle.yaml", kHeader + "extends: base.yaml\nname: middle\nparameters:\n  start: {default: 11}\n");
  dir_.write("cases/top.yaml", kHeader + "extends: ../middle.yaml\nname: top\nparameters:\n  start: {default: 13}\n");
  Registry registry = test::testRegistry();
  const Workflow top = loadWorkflow(dir_.path() / "cases" / "top.yaml", {}, registry);
  EXPECT_EQ(top.name, "top");
  EXPECT_EQ(top.find("count")->params.getInt("start"), 13) << "the derived file's default wins over the middle's 11";
  EXPECT_EQ(load(kHeader + "extends: middle.yaml\n").find("count")->params.getInt("start"), 11)
      << "a default set in the middle reaches through";
  EXPECT_TRUE(mentions(problems(kHeader + "extends: w.yaml\n"), "more than 8 levels of `extends`"))
      << "a workflow extending itself";
}

TEST_F(WorkflowTest, UnknownKeyHasLocationAndSuggestion) {
  const auto found = problems(replace(kValid, "params: {start", "parms: {start"));
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().where.line, 5);
  EXPECT_EQ(found.front().where.column, 39);
  EXPECT_TRUE(mentions(found, "components.count.parms: unknown key 'parms' (did you mean 'params'?)")) << all(found);
}

TEST_F(WorkflowTest, AllProblemsAreReportedTogether) {
  std::string text = replace(kValid, "stable_step: 1.0e-3", "stable_step: -1");
  text = replace(text, "type: series_writer", "type: series_writr");
  const auto found = problems(text);
  EXPECT_TRUE(mentions(found, "value -1 is out of range (0, +inf) s")) << all(found);
  EXPECT_TRUE(mentions(found, "did you mean 'series_writer'?")) << all(found);
}

TEST_F(WorkflowTest, MissingInputIsReported) {
  const auto found = problems(replace(kValid, "  - {from: count.count, to: writer.series}\n", ""));
  EXPECT_TRUE(mentions(found, "input port 'series' (time_series) is not connected")) << all(found);
}

TEST_F(WorkflowTest, PortTypeMismatchIsReported) {
  std::string text = replace(kValid, "  writer:", "  other: {kind: stage, type: other_source}\n  writer:");
  text = replace(text, "from: count.count", "from: other.data");
  text = replace(text, "run: [count]", "run: [count, other]");
  const auto found = problems(text);
  EXPECT_TRUE(mentions(found, "port type mismatch: other.data gives other_data but writer.series takes time_series"))
      << all(found);
}

const std::string kCycle = kHeader + R"(components:
  a: {kind: averager, type: relay}
  b: {kind: averager, type: relay}
graph:
  - {from: a.out, to: b.in}
  - {from: b.out, to: a.in LAG}
schedule:
  - {every: 1, run: [a, b]}
run: {time_step: 1.0e-3, end_time: 1.0e-2}
)";

TEST_F(WorkflowTest, UnlaggedCycleIsRefusedAndLaggedAccepted) {
  const auto found = problems(replace(kCycle, " LAG", ""));
  EXPECT_TRUE(mentions(found, "cycle without a lagged edge: a -> b -> a")) << all(found);
  EXPECT_NO_THROW(load(replace(kCycle, " LAG}", ", lag: 1}")));
}

TEST_F(WorkflowTest, ScheduleChecks) {
  EXPECT_TRUE(mentions(problems(replace(kValid, "  - {every: 1, run: [writer]}\n", "")),
                       "node 'writer' is never run"));
  EXPECT_TRUE(mentions(problems(replace(kValid, "run: [writer]", "run: [writer, count]")), "is already scheduled"));
  EXPECT_TRUE(mentions(problems(replace(kValid, "every: 3, run: [count]", "every: 0, run: [count]")),
                       "expected a whole number of base steps >= 1"));
  const std::string reversed = replace(replace(kValid, "run: [count]}", "run: [writer]}"), "1, run: [writer]}",
                                       "1, run: [count]}");
  EXPECT_TRUE(mentions(problems(reversed), "'writer' runs before 'count'")) << all(problems(reversed));
  EXPECT_TRUE(mentions(problems(replace(kValid, "run: [count]}", "run: [count, cuont]}")),
                       "no component named 'cuont' (did you mean 'count'?)"));
}

TEST_F(WorkflowTest, TimeStepAboveStableLimitIsRefused) {
  const auto found = problems(replace(kValid, "time_step: auto", "time_step: 1.0e-3"));
  EXPECT_TRUE(mentions(found, "is above the stable limit of 'count'")) << all(found);
  EXPECT_NO_THROW(load(replace(kValid, "time_step: auto", "time_step: 3.0e-4")));
}

TEST_F(WorkflowTest, SyntaxErrorHasLocation) {
  const auto found = problems(kHeader + "components: {a: [1, 2}\n");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(mentions(found, "YAML syntax error")) << all(found);
  EXPECT_EQ(found.front().where.line, 2);
}

TEST_F(WorkflowTest, SubCyclingRunsEachNodeAtItsRate) {
  Workflow workflow = load(replace(kValid, "time_step: auto", "time_step: 1.0e-4"));
  RunOptions options;
  options.out_dir = dir_.path() / "run";
  const RunResult result = runWorkflow(workflow, options);
  ASSERT_EQ(result.status, RunStatus::Completed) << result.message;
  EXPECT_EQ(result.summary["steps"], 10);
  std::ifstream in(options.out_dir / "resolved_workflow.json");
  const auto resolved = nlohmann::json::parse(in);
  EXPECT_EQ(resolved["run"]["time_step"], 1.0e-4);
  // Steps 0, 3, 6, 9 of 10: four calls of the every-3 counter.
  EXPECT_EQ(result.summary["n_particles"], 0);
  EXPECT_TRUE(std::filesystem::exists(options.out_dir / "profiles.h5"));
  EXPECT_TRUE(std::filesystem::exists(options.out_dir / "run.log"));
  auto* counter = dynamic_cast<Node*>(workflow.find("count")->object.get());
  ASSERT_NE(counter, nullptr);
  auto series = std::dynamic_pointer_cast<TimeSeries>(counter->output("count"));
  ASSERT_NE(series, nullptr);
  EXPECT_EQ(series->rows(), 4u);
  EXPECT_EQ(series->columns()[1].values.back(), 9.0) << "start 5 plus four calls";
}

// A run of `text`; the counter's series (columns t, count, span, end).
std::shared_ptr<TimeSeries> counterSeries(Workflow& workflow, const RunOptions& options) {
  const RunResult result = runWorkflow(workflow, options);
  EXPECT_EQ(result.status, RunStatus::Completed) << result.message;
  return std::dynamic_pointer_cast<TimeSeries>(dynamic_cast<Node&>(*workflow.find("count")->object).output("count"));
}

// 10 steps of 1e-4 s: the entry is due once 2.5e-4 s have gathered, at the
// ends of steps 3, 6 and 9, each call covering the 3e-4 s since the last one.
// A counter run every 2 or 3 steps, or covering its own step, fails.
TEST_F(WorkflowTest, TimedEntryCoversTheTimeSinceItsLastCall) {
  Workflow workflow = load(timed());
  RunOptions options;
  options.out_dir = dir_.path() / "timed";
  const auto series = counterSeries(workflow, options);
  ASSERT_EQ(series->rows(), 3u);
  const auto& columns = series->columns();
  for (std::size_t call = 0; call < 3; ++call) {
    EXPECT_NEAR(columns[0].values[call], 1.0e-4 * static_cast<double>(3 * call + 2), 1e-15) << "starts of steps 2, 5, 8";
    EXPECT_NEAR(columns[2].values[call], 3.0e-4, 1e-15) << "span of call " << call;
    EXPECT_NEAR(columns[3].values[call], 3.0e-4 * static_cast<double>(call + 1), 1e-15) << "end of call " << call;
  }
  std::ifstream in(options.out_dir / "resolved_workflow.json");
  EXPECT_EQ(nlohmann::json::parse(in)["schedule"][0]["every"], "0.00025 s");
}

// The time a timed entry has gathered is in the checkpoint: a run stopped at
// 5e-4 s and restarted calls the counter where the run straight through does.
TEST_F(WorkflowTest, TimedEntryContinuesAcrossARestart) {
  Workflow first = load(timed());
  RunOptions options;
  options.out_dir = dir_.path() / "restarted";
  options.until = 5.0e-4;
  ASSERT_EQ(counterSeries(first, options)->rows(), 1u);
  Workflow second = load(timed());
  options.until.reset();
  options.restart = options.out_dir / "checkpoint.h5";
  const auto series = counterSeries(second, options);
  ASSERT_EQ(series->rows(), 3u) << "the restored series holds the first call";
  EXPECT_NEAR(series->columns()[3].values[1], 6.0e-4, 1e-15) << "without the gathered 2e-4 s it would be 8e-4";
  EXPECT_NEAR(series->columns()[2].values[1], 3.0e-4, 1e-15);
}

TEST_F(WorkflowTest, TimedEntryBoundsTheStep) {
  const Workflow automatic = load(replace(timed(), "time_step: 1.0e-4", "time_step: auto"));
  EXPECT_DOUBLE_EQ(automatic.run.time_step, 2.5e-4) << automatic.run.time_step_reason;
  EXPECT_NE(automatic.run.time_step_reason.find("every 0.00025 s in the schedule"), std::string::npos);
  EXPECT_TRUE(mentions(problems(replace(timed(), "time_step: 1.0e-4", "time_step: 3.0e-4")),
                       "is longer than the schedule entry `every 0.00025 s`"));
  EXPECT_TRUE(mentions(problems(replace(timed(), "2.5e-4 s", "2.0e-3 s")), "above its stable limit of 0.001 s"));
  EXPECT_TRUE(mentions(problems(replace(timed(), "2.5e-4 s", "-1 s")), "expected a simulated time > 0 in seconds"));
  EXPECT_TRUE(mentions(problems(replace(timed(), "2.5e-4 s", "\"${nope} s\"")), "unknown workflow parameter 'nope'"));
}

}  // namespace
}  // namespace bedload
