// The transient's end (MSER on batch means) and transport_rate's steady-state
// warning. Closed cases: a step from 0 to 1 after 20 of 100 noisy batches is
// cut exactly there (one batch off either way fails); a stationary series is
// not cut; a linear ramp, never stationary, is cut at its half (MSER(d) falls
// as (n - d) / 12). Through the node: Q_s = 0 until t = 2 s, then constant;
// transient_end is 2 s, an average from 1 s warns, one from 3 s does not.
#include <gtest/gtest.h>

#include "bedload/runtime/run_context.hpp"
#include "post_transport_rate/transient.hpp"
#include "post_transport_rate/transport_rate.hpp"
#include "support/runs.hpp"

namespace bedload {
namespace {

double alternating(std::size_t i) { return i % 2 == 0 ? 0.01 : -0.01; }

TEST(Transient, StepIsCutWhereItEnds) {
  std::vector<double> means;
  for (std::size_t i = 0; i < 100; ++i) means.push_back((i < 20 ? 0.0 : 1.0) + alternating(i));
  EXPECT_EQ(plugins::mserTruncation(means), 20u);
}

TEST(Transient, StationarySeriesIsNotCut) {
  std::vector<double> means;
  for (std::size_t i = 0; i < 100; ++i) means.push_back(1.0 + alternating(i));
  EXPECT_EQ(plugins::mserTruncation(means), 0u);
}

TEST(Transient, RampIsCutAtItsHalf) {
  std::vector<double> means;
  for (std::size_t i = 0; i < 100; ++i) means.push_back(static_cast<double>(i));
  EXPECT_EQ(plugins::mserTruncation(means), 50u);
}

// transport_rate over 6 s sampled every 0.1 s from t = 0: Q_s* = 0 before 2 s, then 1 (+- 1 %).
nlohmann::json transportSummary(double average_start) {
  const double d = 6.0e-3, scale = std::sqrt(1.5 * 9.81 * d * d * d);
  auto profiles = std::make_shared<Profiles>();
  profiles->grid = Grid1D::slices(0.0, 1.0e-3, 1);
  const std::size_t column = profiles->addColumn("qs_large", "m/s");
  ParamSet params;
  params.set("d_large", d);
  params.set("density_ratio", 2.5);
  params.set("gravity", 9.81);
  params.set("average_start", average_start);
  params.set("transient_batch", std::int64_t{5});
  params.set("start_after_transient", false);
  params.set("transient_floor", 0.0);
  params.set("target_error", 0.0);
  params.set("average_time", 0.0);
  plugins::TransportRate node(params);
  node.setName("transport");
  node.connectInput("profiles", profiles);
  test::NodeContext node_context(0.1);
  RunContext& context = node_context.get();
  node.connected();
  for (std::int64_t step = 0; step < 60; ++step) {  // t = 0, 0.1, ..., 5.9 s: batches start at 0, 0.5, ...
    context.advanceTo(step);
    const double rate = context.time() < 2.0 - 1e-9 ? 0.0 : 1.0 + alternating(static_cast<std::size_t>(step));
    profiles->values(column)[0] = rate * scale / 1.0e-3;
    node.execute(context);
  }
  node.finalize(context);
  return context.summary();
}

TEST(Transient, AverageInsideTheTransientWarns) {
  const nlohmann::json inside = transportSummary(1.0), after = transportSummary(3.0);
  EXPECT_NEAR(inside.at("transient_end").get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(inside.at("transient_bias_qs_star").get<double>(), -0.2, 1e-3);  // 10 of the 50 samples are 0
  ASSERT_TRUE(inside.contains("warnings"));
  EXPECT_NE(inside["warnings"][0].get<std::string>().find("not stationary before t = 2 s"), std::string::npos);
  EXPECT_NEAR(after.at("transient_end").get<double>(), 2.0, 1e-9);
  EXPECT_FALSE(after.contains("warnings"));
  EXPECT_NEAR(after.at("qs_star").get<double>(), 1.0, 0.002);
}

}  // namespace
}  // namespace bedload
