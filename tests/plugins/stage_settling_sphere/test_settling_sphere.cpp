// The settling sphere against closed forms:
//  - Stokes terminal velocity v_t = (rho_p - rho_f) g d^2 / (18 rho_f nu_f) and
//    transient v(t) = v_t (1 - exp(-t / tau)), tau = rho_p d^2 / (18 rho_f nu_f);
//  - Dallavalle terminal velocity, the root of a v^2 + (b nu_f/d) v = 4/3 (rho_p/rho_f - 1) g d.
// Terminal velocities to 1e-9 relative (a 2 % change of d or a gives 4 % or 2 %);
// the transient to Heun's second order: the error drops 4x when dt halves.
#include <gtest/gtest.h>

#include <cmath>

#include "bedload/data/time_series.hpp"
#include "bedload/runtime/simulation.hpp"
#include "drag_dallavalle/dallavalle_drag.hpp"
#include "drag_stokes/stokes_drag.hpp"
#include "stage_settling_sphere/settling_sphere.hpp"
#include "support/runs.hpp"

namespace bedload {
namespace {

constexpr double kRhoP = 2500.0, kRhoF = 1000.0, kNu = 1.0e-6, kG = 9.81;

std::string workflowText(const std::string& drag_type, double diameter, const std::string& time_step,
                         double end_time) {
  return "format: bedload-workflow/1\ncomponents:\n  drag: {kind: drag_closure, type: " + drag_type +
         "}\n  sphere: {kind: stage, type: settling_sphere, params: {drag: drag, diameter: " +
         std::to_string(diameter) + ", sample_interval: 1.0e-9}}\nschedule:\n  - {every: 1, run: [sphere]}\n" +
         "run: {time_step: " + time_step + ", end_time: " + std::to_string(end_time) + "}\n";
}

struct Settling {
  double final_velocity;
  std::shared_ptr<TimeSeries> series;
};

Settling settle(const std::string& drag_type, double diameter, const std::string& time_step, double end_time) {
  test::TempDir dir;
  const auto run = test::runWorkflowText(
      dir, workflowText(drag_type, diameter, time_step, end_time),
      {plugins::registerDragDallavalle, plugins::registerDragStokes, plugins::registerStageSettlingSphere});
  EXPECT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  return {run.result.summary["settling_velocity"].get<double>(),
          std::dynamic_pointer_cast<TimeSeries>(run.node("sphere").output("series"))};
}

double stokesTerminalVelocity(double d) { return (kRhoP - kRhoF) * kG * d * d / (18.0 * kRhoF * kNu); }
double stokesRelaxationTime(double d) { return kRhoP * d * d / (18.0 * kRhoF * kNu); }

double dallavalleTerminalVelocity(double d, double a, double b) {
  const double linear = b * kNu / d, constant = 4.0 / 3.0 * (kRhoP / kRhoF - 1.0) * kG * d;
  return (-linear + std::sqrt(linear * linear + 4.0 * a * constant)) / (2.0 * a);
}

// |v(t = tau) - exact| for a Stokes run with a given step.
double stokesTransientError(double d, double dt) {
  const double tau = stokesRelaxationTime(d);
  const Settling run = settle("stokes", d, std::to_string(dt), tau);
  const auto& t = run.series->columns()[0].values;
  const auto& v = run.series->columns()[2].values;
  const double exact = stokesTerminalVelocity(d) * (1.0 - std::exp(-t.back() / tau));
  return std::abs(v.back() - exact) / exact;
}

TEST(SettlingSphere, StokesTerminalVelocity) {
  const double d = 1.0e-4;
  const double expected = stokesTerminalVelocity(d);
  const Settling run = settle("stokes", d, "auto", 40.0 * stokesRelaxationTime(d));
  EXPECT_NEAR(run.final_velocity, expected, 1e-9 * expected);
}

TEST(SettlingSphere, DallavalleTerminalVelocity) {
  for (const double d : {1.0e-4, 3.0e-3}) {
    const double expected = dallavalleTerminalVelocity(d, 0.4, 24.4);
    const Settling run = settle("dallavalle_richardson_zaki", d, "auto", d < 1e-3 ? 0.05 : 1.5);
    EXPECT_NEAR(run.final_velocity, expected, 1e-9 * expected) << d;
    EXPECT_GT(std::abs(dallavalleTerminalVelocity(d, 0.44, 24.4) - expected), 1e-6 * expected);
  }
}

TEST(SettlingSphere, StokesTransientIsSecondOrder) {
  const double d = 1.0e-4, tau = stokesRelaxationTime(d);
  const double coarse = stokesTransientError(d, tau / 20.0);
  const double fine = stokesTransientError(d, tau / 40.0);
  EXPECT_LT(coarse, 1e-3);
  EXPECT_NEAR(coarse / fine, 4.0, 0.4) << "Heun's scheme is second order";
}

TEST(SettlingSphere, StepAboveStabilityLimitIsRefused) {
  const double d = 1.0e-4, tau = stokesRelaxationTime(d);
  EXPECT_THROW(settle("stokes", d, std::to_string(2.1 * tau), 10 * tau), InputError);
}

}  // namespace
}  // namespace bedload
