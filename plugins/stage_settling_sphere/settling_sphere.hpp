// settling_sphere (stage): one sphere falling from rest through quiescent
// fluid, the smallest coupled case and a closed-form check of drag closures.
//
//     m dv/dt = (rho_p - rho_f) V g - beta(|v|) v,   m = rho_p V,  V = pi d^3 / 6
//
// (v downward; beta from the drag closure; buoyancy from the hydrostatic
// pressure). Integrated with Heun's explicit second-order scheme, stable for
// dt < 2 tau with tau = m / (d(beta v)/dv) at the terminal velocity, the
// largest drag derivative met from rest. `time_step: auto` takes tau / 20.
// The terminal velocity v_t solves beta(v_t) v_t = (rho_p - rho_f) V g,
// found by bisection with the closure itself:
//   Stokes: v_t = (rho_p - rho_f) g d^2 / (18 rho_f nu_f);
//   Dallavalle (phi = 0): a v^2 + (b nu_f / d) v = 4/3 (rho_p/rho_f - 1) g d.
#pragma once

#include <memory>

#include "bedload/core/registry.hpp"
#include "bedload/data/time_series.hpp"
#include "bedload/interfaces/drag_closure.hpp"

namespace bedload::plugins {

class SettlingSphere : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "settling_sphere";
  static ParamDecl validParams();
  static Ports ports();
  explicit SettlingSphere(const ParamSet& params);

  void initialize(RunContext& context) override;
  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;
  TimeStepLimit timeStepLimit() const override;
  std::size_t particleCount() const override { return 1; }

  double terminalVelocity() const { return terminal_velocity_; }

 private:
  double acceleration(double velocity) const;
  double dragForce(double velocity) const;
  void sample(double time);

  std::shared_ptr<DragClosure> drag_;
  FluidProperties fluid_;
  double diameter_, solid_fraction_, mass_, net_weight_, sample_interval_;
  double velocity_, position_ = 0.0;
  double terminal_velocity_ = 0.0, relaxation_time_ = 0.0;
  double next_sample_ = 0.0;
  std::shared_ptr<TimeSeries> series_;
};

void registerStageSettlingSphere(Registrar& registrar);

}  // namespace bedload::plugins
