#include "bedload_bed.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string_view>

#include <unistd.h>

#include <chrono>
#include <optional>
#include <thread>

#include "bedload/core/checksum.hpp"
#include "bedload/dem/engine.hpp"
#include "bedload/dem/slice_volumes.hpp"
#include "bedload/runtime/run_context.hpp"
#include "bedload/version.hpp"

namespace bedload::plugins {

namespace {

constexpr char kMagic[16] = "bedload-bed/3";  // 3: the top interpolated within a slice, a checksum

double bedHeightOf(const ParamSet& params) {
  const double layers = params.getDouble("bed_height");
  return (layers > 0.0 ? layers : BedloadBed::heightRule(params.getDouble("theta"))) * params.getDouble("d_large");
}

// The deepest flow, in large diameters, that the scene takes for bedload (theta = 1 is about 16 d_l).
constexpr double kDeepestFlow = 200.0;

void checkBed(const ParamSet& params, std::vector<ParamIssue>& issues) {
  const double d_s = params.getDouble("d_small"), d_l = params.getDouble("d_large");
  if (d_s > d_l) issues.push_back({"d_small", "d_small must not exceed d_large (the large grains lie over the small ones)"});
  if (params.getString("mixture") == "bidisperse" && params.getDouble("n_large_layers") * d_l > bedHeightOf(params) + 1e-12)
    issues.push_back({"n_large_layers", fmt::format("N_l d_l exceeds the bed height H = {:.4g} m", bedHeightOf(params))});
  if (params.getDouble("domain_length") * d_s <= 4.0 * d_l)
    issues.push_back({"domain_length", fmt::format("the box (domain_length d_small) must be longer than 4 d_large = {:.4g} m",
                                                   4.0 * d_l)});
  if (params.getDouble("fluid_density") >= params.getDouble("density")) {
    issues.push_back({"fluid_density", "the grains must be denser than the fluid (fluid_density < density)"});
    return;
  }
  const double water_depth = BedScene::waterDepth(params.getDouble("theta"),
                                                  params.getDouble("density") / params.getDouble("fluid_density"), d_l,
                                                  params.getDouble("slope"));
  if (water_depth < d_l)
    issues.push_back({"theta", fmt::format("the water depth this theta gives, h_w = {:.3g} m above the bed top, is less "
                                           "than one large diameter ({:.3g} m): the free surface would lie in the top "
                                           "layer of grains; raise theta",
                                           water_depth, d_l)});
  if (!(water_depth <= kDeepestFlow * d_l))
    issues.push_back({"theta", fmt::format("the water depth this theta gives, h_w = {:.3g} m above the bed top, is more "
                                           "than {:.0f} large diameters: a flow far above bedload (the paper: theta "
                                           "0.1 to 1); lower theta",
                                           water_depth, kDeepestFlow)});
}

// The checksum a cached bed carries: of its positions and its top.
std::uint64_t bedChecksum(const Eigen::Matrix3Xd& positions, double top) {
  return checksumOf(&top, sizeof(top), checksumOf(positions.data(), sizeof(double) * static_cast<std::size_t>(positions.size())));
}

}  // namespace

double BedloadBed::heightRule(double theta) { return theta <= 0.5 ? 8.5 : theta <= 0.7 ? 10.5 : 16.5; }

ParamDecl BedloadBed::validParams() {
  ParamDecl decl("The paper's bed: small under large grains over a rough fixed bottom, rained, settled and cached");
  decl.addReference("contact_law", Kind::ContactLaw, "contact law used to settle the bed");
  decl.addDouble("d_small", "small diameter d_s").unit("m").defaultValue(3.0e-3).greaterThan(0.0);
  decl.addDouble("d_large", "large diameter d_l").unit("m").defaultValue(6.0e-3).greaterThan(0.0);
  decl.addChoice("mixture", {"bidisperse", "monodisperse"},
                 "bidisperse: N_l layers of large over small grains; monodisperse: the reference, all large (N_l = H / d_l)")
      .defaultValue(std::string("bidisperse"));
  decl.addDouble("n_large_layers", "N_l, layers of large grains on top (bidisperse)").unit("1").defaultValue(2.0)
      .atLeast(0.0);
  decl.addDouble("theta", "Shields number on d_l (sets H by the paper's rule)").unit("1").defaultValue(0.45)
      .greaterThan(0.0);
  decl.addChoice("water_depth_from", {"measured_top", "nominal_top"},
                 "where the water depth h_w is measured from: measured_top, the settled bed's top (z = 0, where phi "
                 "falls to half its bulk value); nominal_top, the authors' scripts' mean fixed-sphere centre + d_f/2 + "
                 "N_s d_s + N_l d_l")
      .defaultValue(std::string("measured_top"));
  decl.addDouble("bed_height", "H in d_l; 0 applies the rule 8.5 / 10.5 / 16.5 by theta").unit("1").defaultValue(0.0)
      .atLeast(0.0);
  decl.addDouble("bottom_diameter", "diameter of the rough bottom's fixed spheres; 0: that of the grains resting on it "
                 "(d_small, or d_large when the bed holds no small grain)")
      .unit("m").defaultValue(0.0).atLeast(0.0);
  decl.addDouble("domain_length", "box length in x and y, in d_small").unit("1").defaultValue(30.0).greaterThan(0.0);
  decl.addDouble("density", "grain density rho_p").unit("kg/m^3").defaultValue(2500.0).greaterThan(0.0)
      .sceneConstant("grain_density");
  decl.addDouble("fluid_density", "fluid density rho_f").unit("kg/m^3").defaultValue(1000.0).greaterThan(0.0)
      .sceneConstant("fluid_density");
  decl.addDouble("packing_fraction", "phi_max of the layer rule and of P_max").unit("1").defaultValue(0.61)
      .greaterThan(0.0).lessThan(0.75);
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).greaterThan(0.0)
      .sceneConstant("gravity");
  decl.addDouble("slope", "tan(a) (the flow is driven by gravity along the slope)").unit("1").defaultValue(0.1)
      .greaterThan(0.0)
      .sceneConstant("slope");
  decl.addDouble("settle_energy", "settled when the kinetic energy per grain < this m_s g d_s").unit("1")
      .defaultValue(1.0e-6).greaterThan(0.0);
  decl.addDouble("settle_time_max", "longest settling").unit("s").defaultValue(3.0).greaterThan(0.0);
  decl.addDouble("settle_damping", "numerical damping of the rain, lambda: each force and torque component f "
                 "is reduced by lambda |f| against the velocity (YADE's NewtonIntegrator damping; the authors' "
                 "scripts rain with 0.2); 0: none").unit("1").defaultValue(0.0).atLeast(0.0).lessThan(1.0);
  decl.addString("cache_folder", "folder of settled beds, relative to the run folder's parent ('' : no cache)")
      .defaultValue(std::string("bed_cache"));
  decl.addCrossCheck(checkBed);
  return decl;
}

Ports BedloadBed::ports() {
  return Ports()
      .output<Particles>("particles", "the settled bed, z = 0 at its top")
      .output<BedScene>("scene", "h_w from theta, the fixed bottom, H, z_i, diameters and densities");
}

BedloadBed::BedloadBed(const ParamSet& params)
    : law_(params.reference<ContactLaw>("contact_law")),
      fluid_density_(params.getDouble("fluid_density")),
      gravity_(params.getDouble("gravity")),
      slope_(params.getDouble("slope")),
      settle_energy_(params.getDouble("settle_energy")),
      settle_time_max_(params.getDouble("settle_time_max")),
      settle_damping_(params.getDouble("settle_damping")),
      cache_folder_(params.getString("cache_folder")),
      depth_from_nominal_top_(params.getString("water_depth_from") == "nominal_top") {
  bed_.d_small = params.getDouble("d_small");
  bed_.d_large = params.getDouble("d_large");
  const bool monodisperse = params.getString("mixture") == "monodisperse";
  bed_.n_large_layers = monodisperse ? bedHeightOf(params) / bed_.d_large : params.getDouble("n_large_layers");
  bed_.n_small_layers =
      monodisperse ? 0.0 : std::max(0.0, (bedHeightOf(params) - bed_.n_large_layers * bed_.d_large) / bed_.d_small);
  bed_.bottom_diameter = params.getDouble("bottom_diameter");
  bed_.density = params.getDouble("density");
  bed_.packing_fraction = params.getDouble("packing_fraction");
  particles_ = provide<Particles>("particles");
  const double length = params.getDouble("domain_length") * bed_.d_small;
  particles_->box = {length, length};
  classes_ = addBedClasses(*particles_, bed_);
  scene_ = provide<BedScene>("scene");
  scene_->theta = params.getDouble("theta");
  scene_->water_depth = BedScene::waterDepth(scene_->theta, bed_.density / fluid_density_, bed_.d_large, slope_);
  scene_->bed_height = bed_.height();
  scene_->interface_depth = -bed_.n_large_layers * bed_.d_large;
  scene_->d_small = bed_.d_small;
  scene_->d_large = bed_.d_large;
  scene_->packing_fraction = bed_.packing_fraction;
  scene_->density = bed_.density;
  scene_->fluid_density = fluid_density_;
  scene_->gravity = gravity_;
  scene_->slope = slope_;
}

void BedloadBed::connected() { law_->prepare(*particles_); }

double BedloadBed::bottomDiameter() const {
  return particles_->classes.at(static_cast<std::size_t>(classes_.bottom)).diameter;
}

std::string BedloadBed::cacheKey(std::uint64_t seed) const {
  std::ostringstream key;
  key.precision(17);
  key << kVersion << ' ' << seed << ' ' << bed_.d_small << ' ' << bed_.d_large << ' ' << bed_.n_small_layers << ' '
      << bed_.n_large_layers << ' ' << bed_.density << ' ' << bed_.packing_fraction << ' ' << particles_->box.length_x
      << ' ' << fluid_density_ << ' ' << gravity_ << ' ' << slope_ << ' ' << settle_energy_ << ' ' << settle_time_max_
      << ' ' << bottomDiameter() << ' ' << settle_damping_;
  for (const auto& [constant, value] : law_->resolvedConstants()) key << ' ' << constant << ' ' << value;
  for (const auto& a : particles_->classes)
    for (const auto& b : particles_->classes)
      key << ' ' << law_->binaryContactTime(0.5 * a.diameter, a.mass(), 0.5 * b.diameter, b.fixed ? kInfiniteMass : b.mass(),
                                            settlingImpactVelocity());
  return fmt::format("{:016x}", checksumOf(key.str()));
}

void BedloadBed::initialize(RunContext& context) {
  std::mt19937_64 generator(context.seed());
  const auto [small, large] = placeLooseBed(*particles_, bed_, classes_, generator);
  log().info("{} small and {} large grains over {} fixed of {:.3g} mm; H = {:.4g} m ({:.3g} small + {:.3g} large layers)",
             small, large, particles_->size() - small - large, 1e3 * bottomDiameter(), bed_.height(),
             bed_.n_small_layers, bed_.n_large_layers);
  std::filesystem::path file;
  std::optional<ProcessLock> settling;  // held until the bed is in the cache
  if (!cache_folder_.empty()) {
    file = context.runDirectory().parent_path() / cache_folder_ / (cacheKey(context.seed()) + ".bin");
    settling.emplace(lockBed(file, context));
    reused_ = load(file);
  }
  if (reused_) {
    log().info("reused the settled bed {}", file.string());
  } else {
    settle(context);
    bed_top_ = bedTop();
    particles_->position.row(2).array() -= bed_top_;
    if (!file.empty()) save(file);
  }
  stateGeometry();
}

double BedloadBed::nominalTop() const {
  const Particles& p = *particles_;
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.class_index[i] == classes_.bottom) sum += p.position(2, static_cast<Eigen::Index>(i)), ++count;
  return sum / static_cast<double>(count) + 0.5 * bottomDiameter() + bed_.n_small_layers * bed_.d_small +
         bed_.n_large_layers * bed_.d_large;
}

void BedloadBed::stateGeometry() {
  const double lowest = particles_->lowestFixedHeight();
  scene_->fixed_bottom = lowest;
  scene_->nominal_top = nominalTop();
  scene_->free_surface = (depth_from_nominal_top_ ? scene_->nominal_top : 0.0) + scene_->water_depth;
  scene_->settled = true;
  // A grain below the rough bottom fell through it; one a water depth above the free surface left the flow.
  particles_->floor = lowest - bed_.d_large;
  particles_->ceiling = scene_->free_surface + scene_->water_depth;
  log().info("theta = {:.4g}: h_w = {:.4g} m above the {} bed top, free surface at z = {:.4g} m (the nominal top at z = "
             "{:.4g} m); fixed bottom at z = {:.4g} m, interface z_i = {:.4g} m",
             scene_->theta, scene_->water_depth, depth_from_nominal_top_ ? "nominal" : "measured",
             scene_->free_surface, scene_->nominal_top, lowest, scene_->interface_depth);
}

double BedloadBed::settlingGravity() const {
  return (1.0 - fluid_density_ / bed_.density) * gravity_ * std::cos(std::atan(slope_));
}

// A grain that falls the bed's height under the settling gravity: the fastest impact of the rain.
double BedloadBed::settlingImpactVelocity() const { return std::sqrt(2.0 * settlingGravity() * bed_.height()); }

// Rains the bed under the buoyant bed-normal gravity until it is at rest.
void BedloadBed::settle(const RunContext& context) {
  DemSettings settings;
  settings.gravity = Eigen::Vector3d(0.0, 0.0, -settlingGravity());
  settings.skin = 0.3 * bed_.d_small;
  DemEngine engine(*particles_, law_, settings);
  engine.initialize();
  const double dt = 0.1 * smallestContactTime(*particles_, *law_, settlingImpactVelocity());
  const double small_mass = bed_.density * std::numbers::pi * std::pow(bed_.d_small, 3) / 6.0;
  const double threshold =
      settle_energy_ * small_mass * gravity_ * bed_.d_small * static_cast<double>(particles_->mobileCount());
  std::int64_t step = 0;
  double time = 0.0;
  while (time < settle_time_max_ && (time < 0.2 || particles_->kineticEnergy() > threshold)) {
    if (context.stopRequested())
      throw StopRequested(fmt::format("while settling the bed, at {:.3g} s of its settling; nothing was cached", time));
    if (settle_damping_ > 0.0) dampRain();
    engine.step(dt, ++step);
    time += dt;
  }
  settle_seconds_ = time;
  log().info("settled in {:.3g} s of simulated time ({} steps), kinetic energy {:.3g} J", time, step,
             particles_->kineticEnergy());
  particles_->velocity.setZero();
  particles_->angular_velocity.setZero();
}

// YADE's numerical damping, f_k <- f_k (1 - lambda sign(f_k v_k)) for each component of each
// mobile grain's force and torque, as an external load -lambda |f_k| sign(v_k) from the last
// evaluation's totals (the engine adds it to the next step's and clears it).
void BedloadBed::dampRain() {
  Particles& p = *particles_;
  const auto damping = [&](const Eigen::Matrix3Xd& load, const Eigen::Matrix3Xd& velocity) {
    return (-settle_damping_ * load.array().abs() * velocity.array().sign()).matrix();
  };
  p.external_force = damping(p.force, p.velocity);
  p.external_torque = damping(p.torque, p.angular_velocity);
}

// Height where phi falls to half its bulk value, from slices of d_s / 4: between the
// centres of the highest slice above half and the one over it, by linear
// interpolation (the slice centre alone would move the top, and with it h_w, in
// steps of d_s / 4).
double BedloadBed::bedTop() const {
  const Particles& p = *particles_;
  const double bottom = p.position.row(2).minCoeff() - bed_.d_large, thickness = 0.25 * bed_.d_small;
  const Grid1D grid = Grid1D::slices(
      bottom, thickness,
      static_cast<std::size_t>(std::ceil((p.position.row(2).maxCoeff() + bed_.d_large - bottom) / thickness)));
  std::vector<double> phi(grid.cells(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    forEachCellOfSphere(grid, p.position(2, static_cast<Eigen::Index>(i)), p.radius[i],
                        [&](std::size_t k, double volume) { phi[k] += volume / (p.box.area() * thickness); });
  const double bulk = *std::max_element(phi.begin(), phi.end());
  const double half = 0.5 * bulk;
  std::size_t top = 0;
  for (std::size_t k = 0; k < phi.size(); ++k)
    if (phi[k] > half) top = k;
  const double centre = grid.centres()[top];
  if (top + 1 == phi.size()) return centre;
  return centre + thickness * (phi[top] - half) / (phi[top] - phi[top + 1]);
}

// The lock of the cached bed `file`, waiting while another run settles it.
ProcessLock BedloadBed::lockBed(const std::filesystem::path& file, const RunContext& context) const {
  std::filesystem::create_directories(file.parent_path());
  const std::string lock_file = file.string() + ".lock";
  bool told = false;
  while (true) {
    auto taken = ProcessLock::acquire(lock_file, "the run in " + context.runDirectory().string() + " settling this bed");
    if (auto* lock = std::get_if<ProcessLock>(&taken)) {
      if (told) log().info("took the lock of {}: the run that held it is done or gone", file.string());
      return std::move(*lock);
    }
    if (!told)
      log().info("waiting for {}: {}, to reuse it", file.string(), std::get<LockHolder>(taken).describe());
    told = true;
    if (context.stopRequested()) throw StopRequested("while waiting for " + file.string());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

bool BedloadBed::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  char magic[sizeof(kMagic)] = {};
  std::uint64_t count = 0;
  in.read(magic, sizeof(magic));
  in.read(reinterpret_cast<char*>(&count), sizeof(count));
  if (!in || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0 || count != particles_->size()) {
    log().warn("ignoring the bed cache {}: not a bed of this layout", file.string());
    return false;
  }
  Eigen::Matrix3Xd positions(3, static_cast<Eigen::Index>(count));
  double top = 0.0;
  std::uint64_t checksum = 0;
  in.read(reinterpret_cast<char*>(positions.data()), static_cast<std::streamsize>(sizeof(double) * 3 * count));
  in.read(reinterpret_cast<char*>(&top), sizeof(top));
  in.read(reinterpret_cast<char*>(&checksum), sizeof(checksum));
  const bool whole = in && in.peek() == std::ifstream::traits_type::eof();
  if (!whole || checksum != bedChecksum(positions, top) || !positions.allFinite() || !std::isfinite(top)) {
    log().warn("the bed cache {} is damaged ({}): settling the bed again", file.string(),
               whole ? "its checksum does not match its contents" : "truncated or too long");
    return false;
  }
  bed_top_ = top;
  particles_->position = positions;
  return true;
}

// Written to a temporary file and renamed, so a stopped run never leaves half a bed.
void BedloadBed::save(const std::filesystem::path& file) const {
  std::filesystem::create_directories(file.parent_path());
  // Concurrent runs may settle the same bed, on one machine or on several nodes sharing the folder.
  char host[256] = {};
  gethostname(host, sizeof(host) - 1);
  const auto temporary = file.string() + ".tmp." + host + "." + std::to_string(getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    const std::uint64_t count = particles_->size();
    out.write(kMagic, sizeof(kMagic));
    out.write(reinterpret_cast<const char*>(&count), sizeof(count));
    out.write(reinterpret_cast<const char*>(particles_->position.data()),
              static_cast<std::streamsize>(sizeof(double) * 3 * count));
    out.write(reinterpret_cast<const char*>(&bed_top_), sizeof(bed_top_));
    const std::uint64_t checksum = bedChecksum(particles_->position, bed_top_);
    out.write(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
    out.close();
    if (!out) {  // a full disk: never rename half a bed into the cache
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("cannot write the settled bed " + file.string());
    }
  }
  std::filesystem::rename(temporary, file);
}

void BedloadBed::finalize(RunContext& context) {
  auto& summary = context.summary();
  summary["bed_height"] = bed_.height();
  summary["settled_bed_top"] = bed_top_;  // height of the top above the rough bottom's base, before the shift
  summary["bed_reused"] = reused_;
  summary["settle_time"] = settle_seconds_;
  summary["theta"] = scene_->theta;
  summary["h_w"] = scene_->water_depth;
  summary["water_depth_from"] = depth_from_nominal_top_ ? "nominal_top" : "measured_top";
  summary["nominal_bed_top"] = scene_->nominal_top;  // z of the layer rule's top; z = 0 is the measured one
  summary["free_surface"] = scene_->free_surface;
  summary["z_i"] = scene_->interface_depth;
  summary["d_small"] = bed_.d_small;
  summary["d_large"] = bed_.d_large;
  summary["n_large_layers"] = bed_.n_large_layers;
}

void registerBedloadBed(Registrar& registrar) { registerType<BedloadBed>(registrar); }

}  // namespace bedload::plugins
