#include "slice_averager.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "bedload/core/thread_blocks.hpp"
#include "bedload/io/state_archive.hpp"
#include "bedload/dem/slice_volumes.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

void checkRange(const ParamSet& params, std::vector<ParamIssue>& issues) {
  if (params.has("slice_thickness") != params.has("z_top"))
    issues.push_back({params.has("z_top") ? "z_top" : "slice_thickness",
                      "give both slice_thickness and z_top, or neither and connect the `fluid` input"});
  else if (params.has("z_top") && params.getDouble("z_top") <= params.getDouble("z_bottom"))
    issues.push_back({"z_top", "z_top must be above z_bottom"});
}

constexpr std::size_t kNoColumn = std::numeric_limits<std::size_t>::max();

Grid1D slicesFrom(const ParamSet& params) {
  const double bottom = params.getDouble("z_bottom"), thickness = params.getDouble("slice_thickness");
  return Grid1D::slices(bottom, thickness,
                        static_cast<std::size_t>(std::ceil((params.getDouble("z_top") - bottom) / thickness)));
}

// The sum over items [0, count) of what body(i, add) adds to `size` values
// (add(index, value)): each thread sums its contiguous block of items into a
// vector of its own, and the blocks' vectors are added in block order, so a
// given thread count gives the same values run to run (one thread: the serial
// loop's, to the bit).
template <class Body>
std::vector<double> sumOverBlocks(std::size_t count, std::size_t size, Body&& body) {
  std::vector<std::vector<double>> block_sums(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel num_threads(static_cast<int>(block_sums.size()))
  {
    std::vector<double> sums(size, 0.0);
    const ItemRange share = threadShare(count);
    const auto add = [&](std::size_t index, double value) { sums[index] += value; };
    for (std::size_t i = share.begin; i < share.end; ++i) body(i, add);
    block_sums[static_cast<std::size_t>(omp_get_thread_num())] = std::move(sums);
  }
  std::vector<double> total(size, 0.0);
  for (const auto& sums : block_sums)
    for (std::size_t k = 0; k < sums.size(); ++k) total[k] += sums[k];
  return total;
}

// Per slice: the volume of spheres inside it and their volume-weighted velocity sum.
struct SliceSums {
  std::vector<double> volume_and_momentum;  // per slice k at 4 k: sum V_p^k, then sum V_p^k v_p
};

SliceSums sliceSums(const Particles& p, const Grid1D& grid) {
  return {sumOverBlocks(p.size(), 4 * grid.cells(), [&](std::size_t i, auto&& add) {
    const auto c = static_cast<Eigen::Index>(i);
    forEachCellOfSphere(grid, p.position(2, c), p.radius[i], [&](std::size_t k, double volume) {
      add(4 * k, volume);
      for (std::size_t a = 0; a < 3; ++a) add(4 * k + 1 + a, volume * p.velocity(static_cast<Eigen::Index>(a), c));
    });
  })};
}

Eigen::Vector3d meanVelocity(const SliceSums& sums, std::size_t k) {
  const double* slice = sums.volume_and_momentum.data() + 4 * k;
  return slice[0] > 0.0 ? Eigen::Vector3d(slice[1] / slice[0], slice[2] / slice[0], slice[3] / slice[0])
                        : Eigen::Vector3d::Zero();
}

// Integral over [a, b] of the share of a sphere (centre z0, radius r) lying above the plane z.
double shareAboveIntegral(double z0, double r, double a, double b) {
  const auto primitive = [](double s) { return (2.0 * s - 1.5 * s * s + 0.25 * s * s * s * s + 3.25) / 4.0; };
  const double below = std::max(0.0, std::min(b, z0 - r) - a);  // the share is 1 under the sphere
  const double lo = std::clamp((a - z0) / r, -1.0, 1.0), hi = std::clamp((b - z0) / r, -1.0, 1.0);
  return below + r * (primitive(hi) - primitive(lo));
}

// Calls visit(k, w_k), w_k the slice average of share_j(z) - share_i(z) for a contact between
// spheres i and j: the consistent partition of its force across planes for volume-weighted loads.
template <class Visit>
void forEachSliceOfVolumeShare(const Grid1D& grid, double z_i, double r_i, double z_j, double r_j, Visit&& visit) {
  const auto& faces = grid.faces();
  const auto [first, end] = grid.cellsOverlapping(std::min(z_i - r_i, z_j - r_j), std::max(z_i + r_i, z_j + r_j));
  for (std::size_t k = first; k < end; ++k) {
    const double a = faces[k], b = faces[k + 1];
    const double weight = (shareAboveIntegral(z_j, r_j, a, b) - shareAboveIntegral(z_i, r_i, a, b)) / (b - a);
    if (weight != 0.0) visit(k, weight);
  }
}

std::vector<double> ratio(const std::vector<double>& numerator, const std::vector<double>& denominator) {
  std::vector<double> result(numerator.size(), 0.0);
  for (std::size_t k = 0; k < result.size(); ++k)
    result[k] = denominator[k] != 0.0 ? numerator[k] / denominator[k] : 0.0;
  return result;
}

}  // namespace

void SliceAverager::declareSlices(ParamDecl& decl) {
  decl.addDouble("slice_thickness", "thickness h of the slices (absent: the cells of the `fluid` input)").unit("m")
      .greaterThan(0.0).optional();
  decl.addDouble("z_bottom", "bottom of the lowest slice").unit("m").defaultValue(0.0);
  decl.addDouble("z_top", "top of the profiles (absent: the fluid's free surface)").unit("m").optional();
  decl.addDouble("average_start", "samples from this time on enter the time average").unit("s").defaultValue(0.0)
      .atLeast(0.0);
  decl.addString("group", "HDF5 group of the time-averaged profiles").defaultValue(std::string("/profiles"));
  decl.addCrossCheck(checkRange);
}

SliceAverager::SliceAverager(const ParamSet& params)
    : average_start_(params.getDouble("average_start")),
      group_(params.getString("group")),
      slices_given_(params.has("slice_thickness")) {
  profiles_ = provide<Profiles>("profiles");
  if (slices_given_) profiles_->grid = slicesFrom(params);
}

void SliceAverager::connected() {
  if (slices_given_ == hasInput("fluid"))
    throw std::invalid_argument(slices_given_ ? "give the slices either by slice_thickness/z_top or by the fluid input, not both"
                                              : "no slices: set slice_thickness and z_top, or connect the fluid input");
}

void SliceAverager::initialize(RunContext&) {
  particles_ = &input<Particles>("particles");
  if (!slices_given_) {
    const Grid1D& fluid = input<FluidProfile>("fluid").grid;
    if (fluid.cells() == 0) throw std::logic_error("averager '" + name() + "': schedule the fluid before the averager");
    profiles_->grid = fluid;
  }
  const Grid1D& grid = profiles_->grid;
  inverse_volume_.resize(grid.cells());
  for (std::size_t k = 0; k < grid.cells(); ++k) inverse_volume_[k] = 1.0 / (particles_->box.area() * grid.height(k));
}

// body(i, add) for items [0, count), add(column, k, value) adding to cell k of
// a column of profiles(); on the threads (see sumOverBlocks).
template <class Body>
void SliceAverager::sumOverItems(std::size_t count, Body&& body) {
  Profiles& out = *profiles_;
  const std::size_t cells = out.grid.cells();
  const std::vector<double> sums = sumOverBlocks(count, cells * out.columns().size(), [&](std::size_t i, auto&& add) {
    body(i, [&](std::size_t column, std::size_t k, double value) { add(column * cells + k, value); });
  });
  for (std::size_t c = 0; c < out.columns().size(); ++c)
    for (std::size_t k = 0; k < cells; ++k) out.values(c)[k] += sums[c * cells + k];
}

template <class Body>
void SliceAverager::sumOverParticles(Body&& body) {
  sumOverItems(particles_->size(), std::forward<Body>(body));
}

void SliceAverager::execute(RunContext& context) {
  for (std::size_t c = 0; c < profiles_->columns().size(); ++c) std::fill(profiles_->values(c).begin(), profiles_->values(c).end(), 0.0);
  sample();
  if (context.averagesOpen(context.time(), average_start_)) average_.add(*profiles_);
}

void SliceAverager::saveState(const StateWriter& out) const { average_.save(out.group("average")); }

void SliceAverager::restoreState(const StateReader& in, RunContext&) { average_.restore(in.group("average")); }

void SliceAverager::finalize(RunContext& context) {
  context.summary()[name() + "_samples"] = average_.samples();
  if (average_.samples() == 0) return;
  OutputStore& output = context.output();
  output.writeDoubles(group_ + "/z", profiles_->grid.centres(), "m");
  const auto& columns = profiles_->columns();
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name.rfind('_', 0) != 0) output.writeDoubles(group_ + "/" + columns[c].name, averaged(c), columns[c].unit);
  output.flush();
}

// --- volume_slices ---

ParamDecl VolumeSlices::validParams() {
  ParamDecl decl("Solid fraction (total and per class), mean velocity and drag per volume of horizontal slices");
  declareSlices(decl);
  return decl;
}

Ports VolumeSlices::ports() {
  return Ports()
      .input<Particles>("particles", "the spheres")
      .optionalInput<FluidProfile>("fluid", "slices on the fluid's cells, instead of slice_thickness/z_top")
      .output<Profiles>("profiles", "phi, phi_<class>, qs_<class>, vx, vz, drag_x per slice");
}

void VolumeSlices::initialize(RunContext& context) {
  SliceAverager::initialize(context);
  Profiles& out = profiles();
  phi_ = out.addColumn("phi", "1");
  for (const auto& particle_class : particles().classes)
    class_phi_.push_back(particle_class.fixed ? kNoColumn : out.addColumn("phi_" + particle_class.name, "1"));
  for (const auto& particle_class : particles().classes)
    class_transport_.push_back(particle_class.fixed ? kNoColumn : out.addColumn("qs_" + particle_class.name, "m/s"));
  vx_ = out.addColumn("vx", "m/s");
  vz_ = out.addColumn("vz", "m/s");
  drag_x_ = out.addColumn("drag_x", "N/m^3");
  flux_x_ = out.addColumn("_phi_vx", "m/s");  // '_': averaged helpers, not written
  flux_z_ = out.addColumn("_phi_vz", "m/s");
}

void VolumeSlices::sample() {
  const Particles& p = particles();
  sumOverParticles([&](std::size_t i, auto&& add) {
    const auto c = static_cast<Eigen::Index>(i);
    const std::size_t class_column = class_phi_[static_cast<std::size_t>(p.class_index[i])];
    const std::size_t transport_column = class_transport_[static_cast<std::size_t>(p.class_index[i])];
    const double particle_volume = p.classes[static_cast<std::size_t>(p.class_index[i])].volume();
    forEachCellOfSphere(profiles().grid, p.position(2, c), p.radius[i], [&](std::size_t k, double volume) {
      const double fraction = volume * inverseVolume(k);
      add(phi_, k, fraction);
      if (class_column != kNoColumn) add(class_column, k, fraction);
      if (transport_column != kNoColumn) add(transport_column, k, fraction * p.velocity(0, c));
      add(flux_x_, k, fraction * p.velocity(0, c));
      add(flux_z_, k, fraction * p.velocity(2, c));
      add(drag_x_, k, volume / particle_volume * p.fluid_drag(0, c) * inverseVolume(k));
    });
  });
  Profiles& out = profiles();
  out.values(vx_) = ratio(out.values(flux_x_), out.values(phi_));
  out.values(vz_) = ratio(out.values(flux_z_), out.values(phi_));
}

std::vector<double> VolumeSlices::averaged(std::size_t column) const {
  if (column == vx_) return ratio(average().mean(flux_x_), average().mean(phi_));
  if (column == vz_) return ratio(average().mean(flux_z_), average().mean(phi_));
  return average().mean(column);
}

// --- granular_stress ---

ParamDecl GranularStress::validParams() {
  ParamDecl decl("Granular pressure and shear stress of horizontal slices, kinetic and contact parts");
  declareSlices(decl);
  decl.addDouble("mu_1", "static friction coefficient of mu(I): z_1 is where the measured mu_p falls to it").unit("1")
      .defaultValue(0.35).greaterThan(0.0);
  decl.addChoice("contact_spreading", {"branch", "volume"},
                 "branch: each contact over the slices its branch crosses (the paper's); volume: by the share of "
                 "each sphere's volume above the plane (balances volume-weighted loads exactly)")
      .defaultValue(std::string("branch"));
  return decl;
}

GranularStress::GranularStress(const ParamSet& params)
    : SliceAverager(params),
      volume_spreading_(params.getString("contact_spreading") == "volume"),
      mu_1_(params.getDouble("mu_1")) {}

Ports GranularStress::ports() {
  return Ports()
      .input<Particles>("particles", "the spheres")
      .input<ContactNetwork>("contacts", "the contact forces of the DEM")
      .optionalInput<FluidProfile>("fluid", "slices on the fluid's cells, instead of slice_thickness/z_top")
      .output<Profiles>("profiles", "pressure_p, tau_p (with _kinetic and _contact parts), mu_p per slice");
}

void GranularStress::initialize(RunContext& context) {
  SliceAverager::initialize(context);
  contacts_ = &input<ContactNetwork>("contacts");
  Profiles& out = profiles();
  pressure_ = out.addColumn("pressure_p", "Pa");
  pressure_kinetic_ = out.addColumn("pressure_p_kinetic", "Pa");
  pressure_contact_ = out.addColumn("pressure_p_contact", "Pa");
  tau_ = out.addColumn("tau_p", "Pa");
  tau_kinetic_ = out.addColumn("tau_p_kinetic", "Pa");
  tau_contact_ = out.addColumn("tau_p_contact", "Pa");
  mu_ = out.addColumn("mu_p", "1");
  shear_rate_ = out.addColumn("shear_rate", "1/s");
  d_mean_ = out.addColumn("d_mean", "m");
  inertial_ = out.addColumn("inertial_number", "1");
  phi_ = out.addColumn("_phi", "1");  // '_': averaged helpers of the rheology, not written
  phi_vx_ = out.addColumn("_phi_vx", "m/s");
  phi_d_ = out.addColumn("_phi_d", "m");
  phi_density_ = out.addColumn("_phi_density", "kg/m^3");
}

void GranularStress::sample() {
  addKinetic();
  addContacts();
  Profiles& out = profiles();
  for (std::size_t k = 0; k < out.grid.cells(); ++k) {
    out.values(pressure_)[k] = out.values(pressure_kinetic_)[k] + out.values(pressure_contact_)[k];
    out.values(tau_)[k] = out.values(tau_kinetic_)[k] + out.values(tau_contact_)[k];
  }
  out.values(mu_) = ratio(out.values(tau_), out.values(pressure_));
}

// Kinetic stress of the mobile grains, and the volume fractions the rheology needs (all grains).
void GranularStress::addKinetic() {
  const Particles& p = particles();
  const SliceSums sums = sliceSums(p, profiles().grid);
  sumOverParticles([&](std::size_t i, auto&& add) {
    const auto c = static_cast<Eigen::Index>(i);
    const ParticleClass& particle_class = p.classes[static_cast<std::size_t>(p.class_index[i])];
    const bool mobile = p.fixed[i] == 0;
    forEachCellOfSphere(profiles().grid, p.position(2, c), p.radius[i], [&](std::size_t k, double volume) {
      const double fraction = volume * inverseVolume(k);
      add(phi_, k, fraction);
      add(phi_vx_, k, fraction * p.velocity(0, c));
      add(phi_d_, k, fraction * particle_class.diameter);
      add(phi_density_, k, fraction * particle_class.density);
      if (!mobile) return;
      const Eigen::Vector3d fluctuation = p.velocity.col(c) - meanVelocity(sums, k);
      const double weight = particle_class.density * fraction;
      add(pressure_kinetic_, k, weight * fluctuation.z() * fluctuation.z());
      add(tau_kinetic_, k, -weight * fluctuation.x() * fluctuation.z());
    });
  });
}

void GranularStress::addContacts() {
  const Particles& p = particles();
  const ContactPairs& pairs = *contacts_->pairs;
  const Grid1D& grid = profiles().grid;
  const double inverse_area = 1.0 / p.box.area();
  sumOverItems(pairs.size(), [&](std::size_t c, auto&& add_to) {
    const auto col = static_cast<Eigen::Index>(c);
    const Eigen::Vector3d force = pairs.force.col(col);
    if (force.squaredNorm() == 0.0) return;
    const auto i = static_cast<std::size_t>(pairs.first[c]), j = static_cast<std::size_t>(pairs.second[c]);
    const double z_i = p.position(2, static_cast<Eigen::Index>(i)), z_j = p.position(2, static_cast<Eigen::Index>(j));
    // The force is carried across a plane at z in proportion to w(z): the branch's crossing
    // sign(b_z) [z between the centres], or the difference of volume shares above z.
    const auto add = [&](std::size_t k, double weight) {
      add_to(pressure_contact_, k, -weight * force.z() * inverse_area);
      add_to(tau_contact_, k, weight * force.x() * inverse_area);
    };
    if (volume_spreading_)
      forEachSliceOfVolumeShare(grid, z_i, p.radius[i], z_j, p.radius[j], add);
    else
      forEachCellOfSegment(grid, z_i, z_j, [&](std::size_t k, double fraction) {
        add(k, fraction * (z_j - z_i) / grid.height(k));
      });
  });
}

// d<v_x>/dz of the averaged velocity <phi v_x> / <phi>: central differences, one-sided at the ends.
std::vector<double> GranularStress::shearRate() const {
  const std::vector<double> velocity = ratio(average().mean(phi_vx_), average().mean(phi_));
  const std::size_t n = velocity.size();
  const auto& z = profiles().grid.centres();
  std::vector<double> rate(n, 0.0);
  for (std::size_t k = 0; k < n && n > 1; ++k) {
    const std::size_t below = k == 0 ? 0 : k - 1, above = k + 1 == n ? k : k + 1;
    rate[k] = (velocity[above] - velocity[below]) / (z[above] - z[below]);
  }
  return rate;
}

// I = d |gamma_dot| / sqrt(P / rho_p), where P > 0.
std::vector<double> GranularStress::inertialNumber() const {
  const std::vector<double> rate = shearRate(), diameter = ratio(average().mean(phi_d_), average().mean(phi_));
  const std::vector<double> density = ratio(average().mean(phi_density_), average().mean(phi_));
  const std::vector<double> pressure = average().mean(pressure_);
  std::vector<double> number(rate.size(), 0.0);
  for (std::size_t k = 0; k < number.size(); ++k)
    if (pressure[k] > 0.0 && density[k] > 0.0)
      number[k] = diameter[k] * std::abs(rate[k]) / std::sqrt(pressure[k] / density[k]);
  return number;
}

std::vector<double> GranularStress::averaged(std::size_t column) const {
  if (column == mu_) return ratio(average().mean(tau_), average().mean(pressure_));
  if (column == shear_rate_) return shearRate();
  if (column == d_mean_) return ratio(average().mean(phi_d_), average().mean(phi_));
  if (column == inertial_) return inertialNumber();
  return average().mean(column);
}

// z_1: going down from the surface through the slices holding grains (phi above a tenth
// of its largest value), the first height where mu_p falls to mu_1 (linear interpolation).
std::optional<double> GranularStress::creepingDepth() const {
  const std::vector<double> mu = averaged(mu_), phi = average().mean(phi_);
  const double dense = 0.1 * *std::max_element(phi.begin(), phi.end());
  const auto& z = profiles().grid.centres();
  for (std::size_t k = mu.size(); k-- > 1;) {
    if (phi[k] < dense || phi[k - 1] < dense) continue;
    if (mu[k] > mu_1_ && mu[k - 1] <= mu_1_)
      return z[k - 1] + (mu_1_ - mu[k - 1]) / (mu[k] - mu[k - 1]) * (z[k] - z[k - 1]);
    if (mu[k] <= mu_1_) return std::nullopt;  // mu_p under mu_1 already at the top of the grains
  }
  return std::nullopt;
}

void GranularStress::finalize(RunContext& context) {
  SliceAverager::finalize(context);
  if (average().samples() == 0) return;
  const auto depth = creepingDepth();
  context.summary()["z_1"] = depth ? nlohmann::json(*depth) : nlohmann::json(nullptr);
}

void registerSliceAveragers(Registrar& registrar) {
  registerType<VolumeSlices>(registrar);
  registerType<GranularStress>(registrar);
}

}  // namespace bedload::plugins
