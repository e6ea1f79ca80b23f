// bedload_bed (stage): the paper's bed preparation (Chassagne et al. 2020, sec. II).
//
//  - Height rule H(theta) = 8.5 d_l (theta <= 0.5), 10.5 d_l (<= 0.7), 16.5 d_l above,
//    unless `bed_height` (in d_l) is given; N_s = (H - N_l d_l) / d_s layers of small
//    grains under N_l (fractional allowed) layers of large ones, count_i =
//    phi_max L_x L_y N_i d_i / (pi d_i^3 / 6); box L_x = L_y = `domain_length` d_s.
//    `mixture: monodisperse` is the reference: the same H, all large (N_l = H / d_l).
//  - A rough fixed bottom of spheres at random heights within one diameter, of the
//    diameter of the grains resting on it (d_s, or d_l for the monodisperse
//    reference; `bottom_diameter` overrides it), then the grains on loose
//    lattices, rained and settled with the workflow's contact law under the
//    buoyant bed-normal gravity (1 - rho_f / rho_p) g cos(a)
//    until the kinetic energy per grain is below `settle_energy` m_s g d_s (or
//    `settle_time_max`), with YADE's numerical damping `settle_damping` when set
//    (the authors' scripts rain with 0.2, which leaves a looser bed); then shifted so that z = 0 is the top of the bed at rest
//    (the height where phi falls to half its bulk value).
//  - The settled bed is saved under `cache_folder` (relative to the run folder's
//    parent, so the runs of a sweep share it) with a key from the bed parameters,
//    the seed, the contact law's binary contact times and its resolved constants
//    (P_max, whether its damping is calibrated for the step); a later run with the
//    same key reuses it bit for bit. A run settling a bed holds KEY.bin.lock
//    (process_lock.hpp); another run wanting the same bed meanwhile (the cases
//    of a sweep at other theta, say) waits for it and reuses it, so a bed is
//    settled once and never written by two runs at once. The file carries a
//    checksum of its positions and top (FNV-1a); a file that is truncated, fails
//    it or holds a non-finite value is reported, settled again and replaced.
//  - Shields forcing: `theta` (on d_l) sets the water depth
//    h_w = theta (rho_p / rho_f - 1) d_l / sin(a), stated on the `scene` output
//    with the fixed bottom (the lowest centre of the rough bottom: the fluid's
//    no-slip wall), H and the interface z_i = -N_l d_l. `water_depth_from`
//    says what h_w is measured from: `measured_top`, the free surface at
//    z = h_w above the settled bed's top; or `nominal_top`, as the authors'
//    YADE scripts place it, h_w above the top the layer rule promises,
//        z_nominal = <z of the fixed spheres' centres> + d_f / 2 + N_s d_s + N_l d_l
//    (d_f the fixed spheres' diameter), which a bed settled looser than
//    phi_max lies below (YADE's rain: 0.68 d_l below the settled top).
// Scene facts: the classes, each with its planned count (a rigid-grain contact law weighs them).
#pragma once

#include <filesystem>
#include <memory>

#include "bedload/core/registry.hpp"
#include "bedload/beds/bed_scene.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/beds/packing.hpp"
#include "bedload/interfaces/contact_law.hpp"
#include "bedload/io/process_lock.hpp"

namespace bedload::plugins {

class BedloadBed : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "bedload_bed";
  static ParamDecl validParams();
  static Ports ports();
  explicit BedloadBed(const ParamSet& params);

  void connected() override;
  PlannedSize plannedSize() const override { return {bed_.plannedSpheres(particles_->box), 0.0}; }
  void initialize(RunContext& context) override;
  void execute(RunContext&) override {}
  void finalize(RunContext& context) override;

  // H / d_l of the paper's rule.
  static double heightRule(double theta);

 private:
  std::string cacheKey(std::uint64_t seed) const;
  double bottomDiameter() const;  // of the rough bottom's fixed spheres
  void settle(const RunContext& context);
  void dampRain();  // settle_damping's loads for the next step
  double settlingGravity() const;         // buoyant bed-normal gravity of the rain (m/s^2)
  double settlingImpactVelocity() const;  // sqrt(2 g' H): sizes the settling time step
  double bedTop() const;
  void stateGeometry();
  double nominalTop() const;  // z_nominal of the layer rule (see above)
  bool load(const std::filesystem::path& file);
  ProcessLock lockBed(const std::filesystem::path& file, const RunContext& context) const;
  void save(const std::filesystem::path& file) const;

  std::shared_ptr<ContactLaw> law_;
  std::shared_ptr<Particles> particles_;
  std::shared_ptr<BedScene> scene_;
  BedLayers bed_;
  BedClasses classes_;
  double fluid_density_, gravity_, slope_, settle_energy_, settle_time_max_, settle_damping_;
  std::string cache_folder_;
  double bed_top_ = 0.0, settle_seconds_ = 0.0;
  bool reused_ = false;
  bool depth_from_nominal_top_;  // water_depth_from: nominal_top
};

void registerBedloadBed(Registrar& registrar);

}  // namespace bedload::plugins
