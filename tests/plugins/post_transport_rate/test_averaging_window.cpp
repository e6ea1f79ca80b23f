// The run's averaging window and the target error, through whole runs of a
// synthetic transport rate: Q_s* = min(t / 2 s, 1) (1 + 0.1 x), x an AR(1)
// series (rho = 0.9, correlation time 9.5 samples of 0.01 s), over 30 s.
//   - start_after_transient opens the averages after the ramp (2 s), within
//     4 s of its end, and the mean is that of the steady part (1 within 1.5 %,
//     where an average from 0 s gives 0.967); a second average of the run (the
//     slices' stand-in, a counter of open samples) covers the same window.
//   - the floor holds it to 5 s; a cap inside the ramp opens it there, warns.
//   - with average_time the run ends that long after the window opened.
//   - target_error = 0.02 ends the run early (completed) with a reported
//     relative error of at most 0.02 and at least 200 correlation times.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bedload/core/registry.hpp"
#include "bedload/data/profiles.hpp"
#include "bedload/data/time_series.hpp"
#include "bedload/runtime/run_context.hpp"
#include "post_transport_rate/transport_rate.hpp"
#include "support/runs.hpp"

namespace bedload {
namespace {

const double kScale = std::sqrt(1.5 * 9.81 * 6.0e-3 * 6.0e-3 * 6.0e-3);  // Q_s / Q_s* on d_l = 6 mm

class SyntheticRate : public Node {
 public:
  static constexpr Kind kind = Kind::Averager;
  static constexpr const char* type_name = "synthetic_rate";
  static ParamDecl validParams() { return ParamDecl("a transport rate rising to 1 over 2 s, with AR(1) noise"); }
  static Ports ports() { return Ports().output<Profiles>("profiles", "one slice with qs_large"); }
  explicit SyntheticRate(const ParamSet&) : random_(5) {
    profiles_ = provide<Profiles>("profiles");
    profiles_->grid = Grid1D::slices(0.0, 1.0e-3, 1);
    column_ = profiles_->addColumn("qs_large", "m/s");
  }
  void execute(RunContext& context) override {
    noise_ = 0.9 * noise_ + std::sqrt(1.0 - 0.81) * normal_(random_);
    const double level = std::min(context.time() / 2.0, 1.0);
    profiles_->values(column_)[0] = level * (1.0 + 0.1 * noise_) * kScale / 1.0e-3;
    if (context.averagesOpen(context.time(), 0.0)) context.summary()["open_samples"] = ++open_samples_;
  }

 private:
  std::shared_ptr<Profiles> profiles_;
  std::size_t column_;
  std::mt19937_64 random_;
  std::normal_distribution<double> normal_;
  double noise_ = 0.0;
  std::int64_t open_samples_ = 0;
};

void registerSyntheticRate(Registrar& registrar) { registerType<SyntheticRate>(registrar); }

nlohmann::json runSummary(const std::string& transport_params, RunStatus expected = RunStatus::Completed) {
  test::TempDir dir;
  const std::string text =
      "format: bedload-workflow/1\nphysics: {gravity: 9.81, grain_density: 2500.0, fluid_density: 1000.0}\n"
      "components:\n  rate: {kind: averager, type: synthetic_rate}\n"
      "  transport: {kind: post_processor, type: transport_rate, params: {" + transport_params + "}}\n"
      "graph:\n  - {from: rate.profiles, to: transport.profiles}\n"
      "schedule:\n  - {every: 1, run: [rate, transport]}\n"
      "run: {time_step: 0.01, end_time: 30.0}\n";
  const auto run = test::runWorkflowText(dir, text, {plugins::registerTransportRate, registerSyntheticRate});
  EXPECT_EQ(run.result.status, expected) << run.result.message;
  return run.result.summary;
}

double samplesOf(const nlohmann::json& summary) { return summary.at("open_samples").get<double>(); }

TEST(AveragingWindow, OpensAfterTheTransient) {
  const auto fixed = runSummary("average_start: 0.0");
  EXPECT_LT(fixed.at("qs_star").get<double>(), 0.975);
  const auto steady = runSummary("start_after_transient: true, transient_floor: 1.0, average_start: 20.0");
  const double start = steady.at("average_start").get<double>();
  EXPECT_GT(start, 2.0);
  EXPECT_LT(start, 6.0);
  EXPECT_NEAR(steady.at("qs_star").get<double>(), 1.0, 0.015);
  EXPECT_NEAR(samplesOf(steady), (30.0 - start) / 0.01, 1.0);  // the other average covers the same window
  EXPECT_FALSE(steady.contains("warnings"));
}

TEST(AveragingWindow, FloorAndCap) {
  const auto floored = runSummary("start_after_transient: true, transient_floor: 5.0, average_start: 20.0");
  EXPECT_GE(floored.at("average_start").get<double>(), 5.0 - 1e-9);
  const auto capped = runSummary("start_after_transient: true, transient_floor: 0.5, average_start: 1.5");
  EXPECT_NEAR(capped.at("average_start").get<double>(), 1.5, 0.011);
  ASSERT_TRUE(capped.contains("warnings"));
  EXPECT_NE(capped["warnings"][0].get<std::string>().find("still not steady"), std::string::npos);
}

TEST(AveragingWindow, EndsAnAverageTimeAfterItOpens) {
  const auto summary =
      runSummary("start_after_transient: true, transient_floor: 1.0, average_start: 20.0, average_time: 10.0");
  const double start = summary.at("average_start").get<double>();
  EXPECT_NEAR(summary.at("simulated_time").get<double>(), start + 10.0, 0.02);
  EXPECT_TRUE(summary.contains("ended_early"));
}

TEST(AveragingWindow, TargetErrorEndsTheRunWhenReached) {
  const auto summary = runSummary("average_start: 3.0, target_error: 0.02");
  const double time = summary.at("simulated_time").get<double>();
  EXPECT_LT(time, 29.0);
  EXPECT_LE(summary.at("qs_star_stderr").get<double>(), 0.02 * summary.at("qs_star").get<double>());
  EXPECT_GE(time - 3.0, 200.0 * summary.at("qs_star_correlation_time").get<double>() - 0.02);
  EXPECT_NE(summary.at("ended_early").get<std::string>().find("target error"), std::string::npos);
}

}  // namespace
}  // namespace bedload
