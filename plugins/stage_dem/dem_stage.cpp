#include "dem_stage.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

ParamDecl DemStage::validParams() {
  ParamDecl decl("Discrete-element integrator: spheres in a periodic box under gravity on a slope");
  decl.addReference("contact_law", Kind::ContactLaw, "contact law of the grains");
  decl.addDouble("gravity", "magnitude of gravity |g|").unit("m/s^2").defaultValue(9.81).atLeast(0.0)
      .sceneConstant("gravity");
  decl.addDouble("slope", "bed slope tan(a); g = |g| (sin a, 0, -cos a)").unit("1").defaultValue(0.0).atLeast(0.0)
      .sceneConstant("slope");
  decl.addDouble("skin_ratio", "Verlet skin of two resting spheres as a fraction of the smallest diameter (each "
                               "has half of it as its margin)")
      .unit("1").defaultValue(0.05).greaterThan(0.0).atMost(2.0);
  decl.addDouble("skin_lookahead_steps", "a sphere's Verlet margin grows by the distance it covers in at most this "
                                         "many steps at its speed at the list's rebuild (fewer where a dense flow "
                                         "makes a rebuild cheaper than the pairs a wider margin lists), up to the "
                                         "smallest diameter (less in a narrow box; 0: one skin for all). Only which "
                                         "pairs are listed depends on the skin, never which touch "
                                         "(docs/performance.md, \"Verlet margins\")")
      .unit("1").defaultValue(150.0).atLeast(0.0);
  decl.addInt("reorder_interval", "rebuilds of the neighbour list between reorders of the grains along a "
                                 "space-filling curve, so that neighbours sit close in memory (0: keep the order "
                                 "they were made in; docs/performance.md, \"Grains in space order\")")
      .unit("1").defaultValue(20).atLeast(0);
  decl.addDouble("time_step_fraction", "`time_step: auto` = this fraction of the smallest binary contact time")
      .unit("1").defaultValue(0.15).greaterThan(0.0).atMost(kStableContactTimeFraction);
  decl.addDouble("impact_velocity", "fastest normal impact speed the time step is sized for (laws whose contact time "
                                    "depends on it, e.g. hertz_mindlin: t_c ~ v^-1/5; the linear law ignores it)")
      .unit("m/s").defaultValue(1.0).greaterThan(0.0);
  decl.addDouble("max_overlap_ratio", "stop the run when an overlap exceeds this fraction of the diameter")
      .unit("1").defaultValue(0.25).greaterThan(0.0).atMost(1.0);
  decl.addDouble("max_step_displacement_ratio", "stop the run when a particle moves more than this fraction of its "
                                                "diameter in one step")
      .unit("1").defaultValue(0.1).greaterThan(0.0).atMost(1.0);
  decl.addDouble("sample_interval", "time between rows of the series").unit("s").defaultValue(1.0e-2).greaterThan(0.0);
  return decl;
}

Ports DemStage::ports() {
  return Ports()
      .input<Particles>("particles", "the spheres to move, with their scene; their external force is used and cleared",
                        PortAccess::Modify)
      .output<Particles>("particles", "the same spheres, moved")
      .output<ContactNetwork>("contacts", "the contact pairs with their forces, for stress averages")
      .output<TimeSeries>("series", "t, kinetic_energy, max_overlap, max_overlap_ratio, contacts");
}

DemStage::DemStage(const ParamSet& params)
    : law_(params.reference<ContactLaw>("contact_law")),
      skin_ratio_(params.getDouble("skin_ratio")),
      skin_lookahead_steps_(params.getDouble("skin_lookahead_steps")),
      time_step_fraction_(params.getDouble("time_step_fraction")),
      impact_velocity_(params.getDouble("impact_velocity")),
      sample_interval_(params.getDouble("sample_interval")) {
  settings_.gravity = slopeGravity(params.getDouble("gravity"), params.getDouble("slope"));
  settings_.max_overlap_ratio = params.getDouble("max_overlap_ratio");
  settings_.max_step_displacement_ratio = params.getDouble("max_step_displacement_ratio");
  settings_.reorder_interval = params.getInt("reorder_interval");
  forward("particles", "particles");
  contacts_ = provide<ContactNetwork>("contacts");
  series_ = provide<TimeSeries>("series");
  for (const auto& [column, unit] : {std::pair{"t", "s"}, std::pair{"kinetic_energy", "J"}, std::pair{"max_overlap", "m"},
                                     std::pair{"max_overlap_ratio", "1"}, std::pair{"contacts", "1"}})
    series_->addColumn(column, unit);
}

void DemStage::connected() {
  particles_ = &writableInput<Particles>("particles");
  if (particles_->classes.empty()) throw std::invalid_argument("the particle source states no particle classes");
  settings_.skin = skin_ratio_ * particles_->smallestDiameter();
  law_->prepare(*particles_);
  for (const auto& [constant, value] : law_->resolvedConstants())
    log().info("contact law '{}': {} = {:.6g} (from the scene)", law_->name(), constant, value);
  contact_time_ = smallestContactTime(*particles_, *law_, impact_velocity_);
  // The box check needs only whether margins grow; initialize() sets the lookahead from the run's step.
  settings_.skin_lookahead = skin_lookahead_steps_ * time_step_fraction_ * contact_time_;
  NeighbourList(settings_.skin, settings_.skin_lookahead, law_->historySize()).checkScene(*particles_);
}

TimeStepLimit DemStage::timeStepLimit() const {
  return {kStableContactTimeFraction * contact_time_, time_step_fraction_ * contact_time_,
          fmt::format("DEM contacts, smallest binary contact time t_c = {:.4g} s", contact_time_)};
}

std::size_t DemStage::particleCount() const { return particles_ ? particles_->mobileCount() : 0; }

void DemStage::initialize(RunContext& context) {
  settings_.skin_lookahead = skin_lookahead_steps_ * context.timeStep();
  engine_.emplace(*particles_, law_, settings_);
  engine_->initialize();
  contacts_->pairs = &engine_->neighbours().pairs();
  contacts_->walls = &engine_->neighbours().wallContacts();
  log().info("{} spheres ({} fixed), t_c = {:.4g} s, {:.3g} steps per contact, skin {:.3g} m", particles_->size(),
             particles_->size() - particles_->mobileCount(), contact_time_, contact_time_ / context.timeStep(),
             settings_.skin);
  sample(context.time());
}

void DemStage::execute(RunContext& context) {
  engine_->step(context.nodeTimeStep(), context.step());
  largest_overlap_ratio_ = std::max(largest_overlap_ratio_, engine_->contacts().max_overlap_ratio);
  largest_overlap_ = std::max(largest_overlap_, engine_->contacts().max_overlap);
  const double time = context.callEnd();
  if (time + 1e-9 * context.nodeTimeStep() >= next_sample_) sample(time);
}

void DemStage::sample(double time) {
  const ContactStatistics& contacts = engine_->contacts();
  series_->appendRow({time, particles_->kineticEnergy(), contacts.max_overlap, contacts.max_overlap_ratio,
                      static_cast<double>(contacts.touching)});
  next_sample_ = time + sample_interval_;
}

void DemStage::finalize(RunContext& context) {
  auto& summary = context.summary();
  summary["contact_time"] = contact_time_;
  summary["steps_per_contact"] = contact_time_ / context.timeStep();
  summary["max_overlap_ratio"] = largest_overlap_ratio_;  // of the smaller diameter of the pair, over every step
  summary["largest_overlap"] = largest_overlap_;          // m, over every step
  for (const auto& [constant, value] : law_->resolvedConstants()) summary[constant] = value;  // e.g. P_max (Pa)
  if (!engine_) return;
  summary["neighbour_rebuilds"] = engine_->neighbours().rebuildCount();
  const DemPhaseTimes& times = engine_->phaseTimes();  // wall time of this process's steps
  summary["dem_phase_seconds"] = {{"neighbour_search", times.neighbour_search},
                                  {"contact_forces", times.contact_forces},
                                  {"integration", times.integration}};
  summary["dem_memory_bytes"] = engine_->memoryBytes();
}

void DemStage::saveState(const StateWriter& out) const {
  out.put("next_sample", next_sample_);
  out.put("largest_overlap_ratio", largest_overlap_ratio_);
  out.put("largest_overlap", largest_overlap_);
  engine_->save(out.group("engine"));
}

void DemStage::restoreState(const StateReader& in, RunContext&) {
  next_sample_ = in.getDouble("next_sample");
  largest_overlap_ratio_ = in.getDouble("largest_overlap_ratio");
  largest_overlap_ = in.getDouble("largest_overlap");
  engine_->restore(in.group("engine"));
}

void registerStageDem(Registrar& registrar) { registerType<DemStage>(registrar); }

}  // namespace bedload::plugins
