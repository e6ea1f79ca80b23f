// dem (stage): the discrete-element integrator of the coupled model. It moves
// the particles it is given (input `particles`, passed on as output
// `particles`) with the DemEngine: velocity Verlet, periodic x/y box, Verlet
// neighbour list, gravity g = |g| (sin a, 0, -cos a) with tan a = `slope`,
// external forces from other stages, contact forces from the `contact_law`.
//
// Time step: the smallest binary contact time t_c over the class pairs of the
// scene sets it. `time_step: auto` takes `time_step_fraction` t_c (0.15 by
// default); a step above 0.2 t_c is refused. The limit is that of the packing,
// not of one pair (whose explicit limit is 2 / w0 ~ 0.64 t_c): a small grain
// caged by large ones and the rotations the undamped tangential springs drive
// vibrate several times faster than a binary collision. Measured on a dry
// bidisperse bed at rest on a 0.1 slope (tests/plugins/stage_dem): mean grain
// speed 1e-8 m/s at 0.15 t_c, 4e-6 at 0.2, 2e-4 at 0.22; a 6 mm bed's yield
// slope is the same at 0.05-0.2 t_c and collapses at 0.25.
//
// Series (every `sample_interval`): t, kinetic energy of the mobile grains,
// largest overlap (m and fraction of the diameter), touching contacts.
#pragma once

#include <memory>
#include <optional>

#include "bedload/core/registry.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/data/time_series.hpp"
#include "bedload/dem/engine.hpp"
#include "bedload/interfaces/contact_law.hpp"

namespace bedload::plugins {

class DemStage : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "dem";
  static constexpr double kStableContactTimeFraction = 0.2;
  static ParamDecl validParams();
  static Ports ports();
  explicit DemStage(const ParamSet& params);

  void connected() override;
  void initialize(RunContext& context) override;
  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;
  TimeStepLimit timeStepLimit() const override;
  std::size_t particleCount() const override;

  const DemEngine& engine() const { return *engine_; }

 private:
  void sample(double time);

  std::shared_ptr<ContactLaw> law_;
  DemSettings settings_;
  double skin_ratio_, skin_lookahead_steps_, time_step_fraction_, impact_velocity_, sample_interval_;
  double next_sample_ = 0.0, contact_time_ = 0.0, largest_overlap_ratio_ = 0.0, largest_overlap_ = 0.0;
  Particles* particles_ = nullptr;
  std::optional<DemEngine> engine_;
  std::shared_ptr<ContactNetwork> contacts_;
  std::shared_ptr<TimeSeries> series_;
};

void registerStageDem(Registrar& registrar);

}  // namespace bedload::plugins
