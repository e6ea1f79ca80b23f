#include "settling_sphere.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>

#include "bedload/io/state_archive.hpp"
#include "bedload/core/diagnostics.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

void checkDensities(const ParamSet& params, std::vector<ParamIssue>& issues) {
  if (params.getDouble("particle_density") <= params.getDouble("fluid_density"))
    issues.push_back({"particle_density", "the sphere must be denser than the fluid to settle (particle_density > fluid_density)"});
}

// Root of f on [0, hi] for an increasing f with f(0) < 0, by bisection to rounding.
template <class F>
double increasingRoot(F&& f, double hi) {
  while (f(hi) < 0.0) hi *= 2.0;
  double lo = 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

ParamDecl SettlingSphere::validParams() {
  ParamDecl decl("One sphere settling from rest in quiescent fluid (terminal-velocity check of a drag closure)");
  decl.addReference("drag", Kind::DragClosure, "drag closure");
  decl.addDouble("diameter", "sphere diameter").unit("m").defaultValue(3.0e-3).greaterThan(0.0);
  decl.addDouble("particle_density", "sphere density rho_p").unit("kg/m^3").defaultValue(2500.0).greaterThan(0.0)
      .sceneConstant("grain_density");
  decl.addDouble("fluid_density", "fluid density rho_f").unit("kg/m^3").defaultValue(1000.0).greaterThan(0.0)
      .sceneConstant("fluid_density");
  decl.addDouble("kinematic_viscosity", "fluid kinematic viscosity nu_f").unit("m^2/s").defaultValue(1.0e-6)
      .greaterThan(0.0)
      .sceneConstant("fluid_viscosity");
  decl.addDouble("gravity", "gravitational acceleration").unit("m/s^2").defaultValue(9.81).greaterThan(0.0)
      .sceneConstant("gravity");
  decl.addDouble("solid_fraction", "solid fraction around the sphere (hindrance)").unit("1").defaultValue(0.0)
      .atLeast(0.0).lessThan(0.64);
  decl.addDouble("initial_velocity", "downward velocity at t = 0").unit("m/s").defaultValue(0.0);
  decl.addDouble("sample_interval", "time between rows of the series").unit("s").defaultValue(1.0e-3).greaterThan(0.0);
  decl.addCrossCheck(checkDensities);
  return decl;
}

Ports SettlingSphere::ports() {
  return Ports().output<TimeSeries>("series", "t, depth, velocity, drag coefficient and Re_p of the sphere");
}

SettlingSphere::SettlingSphere(const ParamSet& params)
    : drag_(params.reference<DragClosure>("drag")),
      fluid_{params.getDouble("fluid_density"), params.getDouble("kinematic_viscosity")},
      diameter_(params.getDouble("diameter")),
      solid_fraction_(params.getDouble("solid_fraction")),
      sample_interval_(params.getDouble("sample_interval")),
      velocity_(params.getDouble("initial_velocity")) {
  const double volume = std::numbers::pi * diameter_ * diameter_ * diameter_ / 6.0;
  const double rho_p = params.getDouble("particle_density");
  mass_ = rho_p * volume;
  net_weight_ = (rho_p - fluid_.density) * volume * params.getDouble("gravity");
  terminal_velocity_ = increasingRoot([this](double v) { return dragForce(v) - net_weight_; }, 1e-3);
  const double step = 1e-6 * terminal_velocity_;
  const double slope = (dragForce(terminal_velocity_ + step) - dragForce(terminal_velocity_ - step)) / (2.0 * step);
  relaxation_time_ = mass_ / slope;
  series_ = provide<TimeSeries>("series");
  series_->addColumn("t", "s");
  series_->addColumn("depth", "m");
  series_->addColumn("velocity", "m/s");
  series_->addColumn("drag_coefficient", "1");
  series_->addColumn("reynolds", "1");
}

double SettlingSphere::dragForce(double velocity) const {
  return drag_->dragFactor(std::abs(velocity), diameter_, solid_fraction_, fluid_) * velocity;
}

double SettlingSphere::acceleration(double velocity) const { return (net_weight_ - dragForce(velocity)) / mass_; }

TimeStepLimit SettlingSphere::timeStepLimit() const {
  return {2.0 * relaxation_time_, relaxation_time_ / 20.0,
          "explicit Heun integration of the drag relaxation, tau = " + std::to_string(relaxation_time_) + " s"};
}

void SettlingSphere::initialize(RunContext& context) {
  log().info("terminal velocity of the closure: {:.6g} m/s, relaxation time {:.4g} s", terminal_velocity_,
             relaxation_time_);
  sample(context.time());
}

void SettlingSphere::execute(RunContext& context) {
  const double dt = context.nodeTimeStep();
  const double a0 = acceleration(velocity_);
  const double predicted = velocity_ + dt * a0;
  const double a1 = acceleration(predicted);
  const double next = velocity_ + 0.5 * dt * (a0 + a1);
  if (!std::isfinite(next))
    throw SimulationError("settling_sphere '" + name() + "': velocity is not finite at step " +
                          std::to_string(context.step()) + " (t = " + std::to_string(context.time()) + " s)");
  position_ += 0.5 * dt * (velocity_ + next);
  velocity_ = next;
  const double time = context.time() + dt;
  if (time + 1e-12 * dt >= next_sample_) sample(time);
}

void SettlingSphere::sample(double time) {
  const double speed = std::abs(velocity_);
  const double beta = drag_->dragFactor(speed, diameter_, solid_fraction_, fluid_);
  const double area = std::numbers::pi * diameter_ * diameter_ / 4.0;
  const double drag_coefficient = speed > 0.0 ? beta / (0.5 * fluid_.density * area * speed) : 0.0;
  series_->appendRow({time, position_, velocity_, drag_coefficient, speed * diameter_ / fluid_.kinematic_viscosity});
  next_sample_ = time + sample_interval_;
}

void SettlingSphere::finalize(RunContext& context) {
  auto& summary = context.summary();
  summary["settling_velocity"] = velocity_;
  summary["terminal_velocity"] = terminal_velocity_;
  summary["relaxation_time"] = relaxation_time_;
  summary["settling_reynolds"] = std::abs(velocity_) * diameter_ / fluid_.kinematic_viscosity;
  summary["drag_closure"] = drag_->name();
}

void SettlingSphere::saveState(const StateWriter& out) const {
  out.put("velocity", velocity_);
  out.put("position", position_);
  out.put("next_sample", next_sample_);
}

void SettlingSphere::restoreState(const StateReader& in, RunContext&) {
  velocity_ = in.getDouble("velocity");
  position_ = in.getDouble("position");
  next_sample_ = in.getDouble("next_sample");
}

void registerStageSettlingSphere(Registrar& registrar) { registerType<SettlingSphere>(registrar); }

}  // namespace bedload::plugins
