// Horizontal-slice averagers (kind `averager`) over the whole periodic box.
//
// volume_slices: per slice k of height h_k and volume V = L_x L_y h_k, with V_p^k
// the exact part of sphere p inside slice k (spherical caps),
//     phi_k   = sum_p V_p^k / V,   phi_c,k for each mobile class c,
//     <v>_k   = sum_p V_p^k v_p / sum_p V_p^k          (vx, vz),
//     q_s,c,k = sum_{p in c} V_p^k v_x,p / V = phi_c <v_x>_c   (qs_<class>, per class),
//     n<f_x>_k = sum_p (V_p^k / V_p) f^D_x,p / V        (drag_x: the fluid drag on
//               the grains per unit volume, from the fluid_forces stage).
// granular_stress: the granular stress of the slice (Chassagne et al. 2020, sec. II),
//     kinetic:  P = sum_p rho_p V_p^k (v'_z)^2 / V,  tau = -sum_p rho_p V_p^k v'_x v'_z / V,
//               v' = v_p - <v>_k (fluctuation about the slice mean);
//     contact:  P = -sum_c w_c^k F_z b_z / V,  tau = sum_c w_c^k F_x b_z / V,
//               F the force on the first sphere, b the branch vector to the second,
//               w_c^k the fraction of the branch's height inside slice k
//               (`contact_spreading: branch`, the paper's), or, with `volume`,
//               w_c^k = slice mean of chi_j(z) - chi_i(z), chi the share of a
//               sphere's volume above z: the partition under which the stress
//               balances the volume-weighted weight and drag exactly;
// then the rheology of the time averages: shear_rate = d<v_x>/dz (<v_x> = <phi v_x>/<phi>),
// d_mean = sum_c phi_c d_c / phi, inertial_number I = d_mean |shear_rate| / sqrt(P_p / rho_p);
// summary z_1, the height where mu_p falls to `mu_1` going down from the surface.
// P^p is the normal load per area across a horizontal plane and tau^p the
// downstream force per area that the grains above exert on those below; both
// are positive in a sheared bed. mu_p = tau_p / P_p.
// Fixed spheres count in the contact part and the volume, not in velocities.
// Sphere-wall contacts are not included.
//
// Slices: `slice_thickness` from `z_bottom` to `z_top`, or the cells of the
// fluid grid (optional input `fluid`, uniform or stretched), so that the
// profiles share the fluid's axis /profiles/z.
// Each execute() takes one sample (schedule it `every: N` steps); samples at
// t >= average_start enter the time average, written at the end under
// `group` (default /profiles): z (slice centres) and the type's columns;
// velocities are averaged as <phi v> / <phi>.
#pragma once

#include <memory>
#include <optional>

#include "bedload/core/registry.hpp"
#include "bedload/data/fluid_profile.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/data/profiles.hpp"
#include "bedload/interfaces/contact_law.hpp"

namespace bedload::plugins {

// The slicing, sampling and writing shared by the slice averagers.
class SliceAverager : public Node {
 public:
  static void declareSlices(ParamDecl& decl);
  explicit SliceAverager(const ParamSet& params);

  void connected() override;
  void initialize(RunContext& context) override;
  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;

 protected:
  // Fills profiles() for the current state.
  virtual void sample() = 0;
  // The time-averaged column to write, by index in profiles().
  virtual std::vector<double> averaged(std::size_t column) const { return average_.mean(column); }
  Profiles& profiles() { return *profiles_; }
  const Profiles& profiles() const { return *profiles_; }
  const ProfileAverage& average() const { return average_; }
  const Particles& particles() const { return *particles_; }
  // 1 / (L_x L_y h_k), the inverse volume of slice k.
  double inverseVolume(std::size_t k) const { return inverse_volume_[k]; }
  // Adds to profiles() what body(i, add) adds for items i in [0, count) (or
  // every particle), add(column, k, value) adding to cell k of a column: on
  // the threads, each into its own sums, added in block order.
  template <class Body>
  void sumOverItems(std::size_t count, Body&& body);
  template <class Body>
  void sumOverParticles(Body&& body);

 private:
  std::shared_ptr<Profiles> profiles_;
  const Particles* particles_ = nullptr;
  ProfileAverage average_;
  std::vector<double> inverse_volume_;
  double average_start_;
  std::string group_;
  bool slices_given_;  // slice_thickness and z_top set (else the fluid's cells)
};

class VolumeSlices : public SliceAverager {
 public:
  static constexpr Kind kind = Kind::Averager;
  static constexpr const char* type_name = "volume_slices";
  static ParamDecl validParams();
  static Ports ports();
  explicit VolumeSlices(const ParamSet& params) : SliceAverager(params) {}
  void initialize(RunContext& context) override;

 protected:
  void sample() override;
  std::vector<double> averaged(std::size_t column) const override;

 private:
  std::size_t phi_ = 0, vx_ = 0, vz_ = 0, drag_x_ = 0, flux_x_ = 0, flux_z_ = 0;
  std::vector<std::size_t> class_phi_;        // column per class (mobile classes only)
  std::vector<std::size_t> class_transport_;  // q_s of each mobile class
};

class GranularStress : public SliceAverager {
 public:
  static constexpr Kind kind = Kind::Averager;
  static constexpr const char* type_name = "granular_stress";
  static ParamDecl validParams();
  static Ports ports();
  explicit GranularStress(const ParamSet& params);
  void initialize(RunContext& context) override;
  void finalize(RunContext& context) override;

 protected:
  void sample() override;
  std::vector<double> averaged(std::size_t column) const override;

 private:
  std::vector<double> shearRate() const;
  std::vector<double> inertialNumber() const;
  std::optional<double> creepingDepth() const;
  void addKinetic();
  void addContacts();
  const ContactNetwork* contacts_ = nullptr;
  bool volume_spreading_;
  double mu_1_;
  std::size_t pressure_ = 0, pressure_kinetic_ = 0, pressure_contact_ = 0;
  std::size_t tau_ = 0, tau_kinetic_ = 0, tau_contact_ = 0, mu_ = 0;
  std::size_t shear_rate_ = 0, d_mean_ = 0, inertial_ = 0, phi_ = 0, phi_vx_ = 0, phi_d_ = 0, phi_density_ = 0;
};

void registerSliceAveragers(Registrar& registrar);

}  // namespace bedload::plugins
