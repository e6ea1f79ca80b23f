#include "fluid_1d.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "bedload/io/state_archive.hpp"
#include "bedload/core/diagnostics.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

void checkDomain(const ParamSet& params, std::vector<ParamIssue>& issues) {
  if (params.has("bottom") != params.has("free_surface"))
    issues.push_back({params.has("bottom") ? "free_surface" : "bottom",
                      "give both `bottom` and `free_surface`, or neither and connect the `scene` input"});
  else if (params.has("bottom") && params.getDouble("free_surface") <= params.getDouble("bottom"))
    issues.push_back({"free_surface", "the free surface must be above the bottom of the fluid domain"});
}

// Solves the symmetric tridiagonal system of an implicit step in place,
//     diagonal_k x_k - c_k x_{k-1} - c_{k+1} x_{k+1} = rhs_k   (k = 0 .. n - 1),
// c = conductance at the faces (face k between cells k - 1 and k; faces 0 and
// n couple no cell). Twisted elimination: the rows are eliminated from the top
// and from the bottom at once, the two sweeps meeting at the middle row, so
// the chain of dependent divisions of Thomas' algorithm runs as two
// interleaved halves, with the same operations per row; the back substitution
// spreads up and down from the middle row, again as two interleaved chains.
// Each pivot is replaced by its reciprocal once final, so the substitution
// multiplies. `diagonal` is overwritten.
void solveSymmetricTridiagonal(const std::vector<double>& conductance, std::vector<double>& diagonal,
                               std::vector<double>& rhs) {
  const std::size_t n = diagonal.size(), middle = n / 2;
  std::vector<double>& pivot = diagonal;
  const auto eliminate = [&](std::size_t row, std::size_t from, double coupling) {  // `from` is settled
    const double factor = coupling * pivot[from];
    pivot[row] -= factor * coupling;
    rhs[row] += factor * rhs[from];
  };
  const auto settle = [&](std::size_t row) { pivot[row] = 1.0 / pivot[row]; };
  if (middle > 0) settle(0);
  if (n - 1 > middle) settle(n - 1);
  const std::size_t sweep = std::max(middle, n - 1 - middle);  // rows 1 .. middle - 1 and n - 2 .. middle + 1
  for (std::size_t s = 1; s < sweep; ++s) {
    if (s < middle) eliminate(s, s - 1, conductance[s]), settle(s);
    if (const std::size_t row = n - 1 - s; row > middle) eliminate(row, row + 1, conductance[row + 1]), settle(row);
  }
  if (middle > 0) eliminate(middle, middle - 1, conductance[middle]);
  if (middle + 1 < n) eliminate(middle, middle + 1, conductance[middle + 1]);
  rhs[middle] /= pivot[middle];
  for (std::size_t s = 1; s <= sweep; ++s) {
    if (s <= middle) rhs[middle - s] = (rhs[middle - s] + conductance[middle - s + 1] * rhs[middle - s + 1]) * pivot[middle - s];
    if (const std::size_t row = middle + s; row < n) rhs[row] = (rhs[row] + conductance[row] * rhs[row - 1]) * pivot[row];
  }
}

// n_cells over [bottom, top], each cell `ratio` times the one below, the top one `stretching` times the bottom one.
Grid1D stretchedGrid(double bottom, double top, std::size_t cells, double stretching) {
  const double ratio = cells > 1 ? std::pow(stretching, 1.0 / static_cast<double>(cells - 1)) : 1.0;
  return Grid1D::stretched(bottom, top, cells, ratio);
}

// Distance between the centres on either side of each face (the wall for face 0).
double faceSpacing(const Grid1D& grid, std::size_t face) {
  const auto& centres = grid.centres();
  return face == 0 ? centres[0] - grid.bottom() : centres[face] - centres[face - 1];
}

std::vector<double> facesToCentres(const std::vector<double>& faces) {
  std::vector<double> centres(faces.size() - 1);
  for (std::size_t k = 0; k < centres.size(); ++k) centres[k] = 0.5 * (faces[k] + faces[k + 1]);
  return centres;
}

}  // namespace

ParamDecl Fluid1D::validParams() {
  ParamDecl decl("1-D turbulent fluid (mixing length), implicit in time, from a no-slip bottom to the free surface");
  decl.addReference("turbulence", Kind::TurbulenceModel, "mixing-length model");
  decl.addDouble("bottom", "z of the no-slip bottom of the fluid domain (absent: the scene's fixed bottom)").unit("m")
      .optional();
  decl.addDouble("free_surface", "z of the free surface (absent: h_w of the scene)").unit("m").optional();
  decl.addInt("n_cells", "number of cells").unit("1").defaultValue(200).atLeast(2);
  decl.addDouble("stretching", "top cell height / bottom cell height (1: uniform)").unit("1").defaultValue(1.0)
      .greaterThan(0.0);
  decl.addDouble("fluid_density", "rho_f").unit("kg/m^3").defaultValue(1000.0).greaterThan(0.0)
      .sceneConstant("fluid_density");
  decl.addDouble("kinematic_viscosity", "nu_f").unit("m^2/s").defaultValue(1.0e-6).greaterThan(0.0)
      .sceneConstant("fluid_viscosity");
  decl.addDouble("gravity", "|g|").unit("m/s^2").defaultValue(9.81).atLeast(0.0)
      .sceneConstant("gravity");
  decl.addDouble("slope", "tan(a) of the bed").unit("1").defaultValue(0.1).atLeast(0.0)
      .sceneConstant("slope");
  decl.addDouble("fluid_time_step", "largest fluid step within a call").unit("s").defaultValue(1.0e-5)
      .greaterThan(0.0);
  decl.retire("coupling_period", "the coupling period is a schedule entry now: {every: 1.0e-2 s, run: [fluid]}");
  decl.addDouble("initial_velocity", "uniform velocity at t = 0").unit("m/s").defaultValue(0.0);
  decl.addDouble("held_bed_spinup",
                 "fluid time solved at the first solve over the grains held as they are, before they feel the "
                 "fluid (YADE's HydroForceEngine scripts: 1 s; 0: none); takes no simulated time")
      .unit("s").defaultValue(0.0).atLeast(0.0);
  decl.addDouble("tolerance", "convergence of the implicit step: bound on the error of its velocity, or its last Newton change, / largest velocity").unit("1")
      .defaultValue(1.0e-10).greaterThan(0.0);
  decl.addInt("max_iterations", "iterations before the step is declared failed").unit("1").defaultValue(100)
      .atLeast(1);
  decl.addDouble("average_start", "time from which profiles are averaged").unit("s").defaultValue(0.0).atLeast(0.0);
  decl.addString("group", "HDF5 group of the averaged profiles").defaultValue(std::string("/profiles"));
  decl.addCrossCheck(checkDomain);
  return decl;
}

Ports Fluid1D::ports() {
  return Ports()
      .optionalInput<DragExchange>("exchange",
                                   "grains' momentum and drag per cell (from fluid_forces), to which the fluid adds its "
                                   "correction for the grains; absent: clear water",
                                   PortAccess::Accumulate)
      .optionalInput<BedScene>("scene", "the domain [fixed bottom, h_w] of a bedload scene, instead of bottom/free_surface")
      .output<FluidProfile>("fluid", "velocity, solid fraction, eddy viscosity and Reynolds stress")
      .output<TimeSeries>("series", "t, surface_velocity, bed_shear_stress, iterations");
}

Fluid1D::Fluid1D(const ParamSet& params)
    : turbulence_(params.reference<TurbulenceModel>("turbulence")),
      driving_acceleration_(params.getDouble("gravity") * std::sin(std::atan(params.getDouble("slope")))),
      fluid_time_step_(params.getDouble("fluid_time_step")),
      tolerance_(params.getDouble("tolerance")),
      average_start_(params.getDouble("average_start")),
      max_iterations_(static_cast<int>(params.getInt("max_iterations"))),
      group_(params.getString("group")),
      cells_(static_cast<std::size_t>(params.getInt("n_cells"))),
      stretching_(params.getDouble("stretching")),
      initial_velocity_(params.getDouble("initial_velocity")),
      held_bed_spinup_(params.getDouble("held_bed_spinup")),
      domain_given_(params.has("bottom")) {
  profile_ = provide<FluidProfile>("fluid");
  profile_->density = params.getDouble("fluid_density");
  profile_->kinematic_viscosity = params.getDouble("kinematic_viscosity");
  if (domain_given_) buildGrid(params.getDouble("bottom"), params.getDouble("free_surface"));
  series_ = provide<TimeSeries>("series");
  for (const auto& [column, unit] : {std::pair{"t", "s"}, std::pair{"surface_velocity", "m/s"},
                                     std::pair{"bed_shear_stress", "Pa"}, std::pair{"iterations", "1"}})
    series_->addColumn(column, unit);
}

void Fluid1D::connected() {
  if (domain_given_ == hasInput("scene"))
    throw std::invalid_argument(domain_given_ ? "give the domain either by bottom/free_surface or by the scene input, not both"
                                              : "no fluid domain: set bottom and free_surface, or connect the scene input");
  if (domain_given_) return;
  // The bed's slices are the fluid's cells: a cell must not be coarser than a small grain.
  const BedScene& scene = input<BedScene>("scene");
  const Grid1D grid = stretchedGrid(-scene.bed_height, scene.water_depth, cells_, stretching_);
  double coarsest = 0.0;
  for (std::size_t k = 0; k < grid.cells(); ++k) coarsest = std::max(coarsest, grid.height(k));
  if (coarsest > scene.d_small)
    throw std::invalid_argument(fmt::format(
        "n_cells: {} cells over the bed and the flow (about {:.3g} m) are up to {:.3g} m high, coarser than the small "
        "diameter d_s = {:.3g} m; the profiles would not resolve the grains: use n_cells >= {}",
        cells_, scene.water_depth + scene.bed_height, coarsest, scene.d_small,
        static_cast<std::size_t>(std::ceil(static_cast<double>(cells_) * coarsest / scene.d_small))));
}

void Fluid1D::buildGrid(double bottom, double free_surface) {
  profile_->grid = stretchedGrid(bottom, free_surface, cells_, stretching_);
  const std::size_t cells = profile_->grid.cells();
  profile_->velocity.assign(cells, initial_velocity_);
  profile_->solid_fraction.assign(cells, 0.0);
  profile_->eddy_viscosity.assign(cells + 1, 0.0);
  profile_->reynolds_stress.assign(cells + 1, 0.0);
  profile_->shear_stress.assign(cells + 1, 0.0);
  shear_rate_.assign(cells + 1, 0.0);
  face_solid_fraction_.assign(cells + 1, 0.0);
  drag_rate_.assign(cells, 0.0);
  drag_source_.assign(cells, 0.0);
  inverse_face_spacing_.assign(cells + 1, 0.0);
  for (std::size_t f = 0; f < cells; ++f) inverse_face_spacing_[f] = 1.0 / faceSpacing(profile_->grid, f);
  cell_mass_.assign(cells, 0.0);
  conductance_.assign(cells + 1, 0.0);  // the top face's stays 0: the free surface couples no cell
  offset_.assign(cells + 1, 0.0);
  diagonal_.assign(cells, 0.0);
  solution_.assign(cells, 0.0);
  flux_.assign(cells + 1, 0.0);
  solid_fraction_terms_ready_ = false;
}

TimeStepLimit Fluid1D::timeStepLimit() const {
  // Implicit: no stability limit; alone in a workflow it steps at its own fluid step.
  return {std::numeric_limits<double>::infinity(), fluid_time_step_, "fluid_1d: fluid_time_step"};
}

// What depends on the solid fraction alone, which changes only between
// coupling periods: the faces' solid fraction, the mixing length there and
// each cell's fluid mass per unit area rho (1 - phi) h.
void Fluid1D::prepareSolidFractionTerms() {
  const FluidProfile& p = *profile_;
  const std::size_t cells = p.grid.cells();
  const auto& phi = p.solid_fraction;
  face_solid_fraction_[0] = phi[0];
  face_solid_fraction_[cells] = phi[cells - 1];
  for (std::size_t f = 1; f < cells; ++f) face_solid_fraction_[f] = 0.5 * (phi[f - 1] + phi[f]);
  mixing_length_.resize(cells + 1);
  turbulence_->mixingLength(p.grid, phi, mixing_length_);
  for (std::size_t k = 0; k < cells; ++k) cell_mass_[k] = p.density * (1.0 - phi[k]) * p.grid.height(k);
  solid_fraction_terms_ready_ = true;
}

// du/dz and nu_t = l_m^2 |du/dz| at the faces for the velocity u.
void Fluid1D::updateTurbulence(const std::vector<double>& u) {
  const std::size_t cells = profile_->grid.cells();
  shear_rate_[0] = u[0] * inverse_face_spacing_[0];
  shear_rate_[cells] = 0.0;  // free surface: no stress
  for (std::size_t f = 1; f < cells; ++f) shear_rate_[f] = (u[f] - u[f - 1]) * inverse_face_spacing_[f];
  auto& eddy_viscosity = profile_->eddy_viscosity;
  for (std::size_t f = 0; f <= cells; ++f)
    eddy_viscosity[f] = mixing_length_[f] * mixing_length_[f] * std::abs(shear_rate_[f]);
}

// Newton's method on the nonlinear flux F(g) = rho (1 - phi) (nu + l^2 |g|) g, g = du/dz:
// linearised about the current iterate g*, F ~ rho (1 - phi) [(nu + 2 nu_t*) g - nu_t* g*],
// each iteration is one tridiagonal solve; it converges quadratically. An
// iterate u is accepted when a bound on its error, or its change from the
// iterate before (the test for long steps, whose bound stays at the rounding
// of a small m / dt), is below `tolerance` times its largest velocity. The
// bound: the step's Jacobian M / dt + beta + dF/du is an M-matrix whose
// diagonal exceeds the off-diagonal sum by at least m_k / dt + beta_k in every
// row (m_k the cell's fluid mass, beta_k its drag rate), so |u - u_exact| <=
// max |R(u)| / min_k (m_k / dt + beta_k), with R the residual of the nonlinear
// step. From the last step's velocity one iteration almost always meets 1e-10
// in the flowing bed, where the change test took two.
int Fluid1D::advance(double dt) {
  FluidProfile& p = *profile_;
  const std::size_t cells = p.grid.cells();
  const double rho = p.density, nu = p.kinematic_viscosity;
  if (!solid_fraction_terms_ready_) prepareSolidFractionTerms();
  iterate_ = p.velocity;
  updateTurbulence(iterate_);
  for (int iteration = 1; iteration <= max_iterations_; ++iteration) {
    for (std::size_t f = 0; f < cells; ++f) {  // the top face (f = cells) carries no stress
      const double open = rho * (1.0 - face_solid_fraction_[f]);
      conductance_[f] = open * (nu + 2.0 * p.eddy_viscosity[f]) * inverse_face_spacing_[f];
      offset_[f] = -open * p.eddy_viscosity[f] * shear_rate_[f];
    }
    double margin = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < cells; ++k) {
      const double mass = cell_mass_[k];
      diagonal_[k] = mass / dt + conductance_[k] + conductance_[k + 1] + drag_rate_[k];
      solution_[k] = mass / dt * p.velocity[k] + mass * driving_acceleration_ + offset_[k + 1] - offset_[k] + drag_source_[k];
      margin = std::min(margin, mass / dt + drag_rate_[k]);
    }
    solveSymmetricTridiagonal(conductance_, diagonal_, solution_);
    iterate_.swap(solution_);
    updateTurbulence(iterate_);
    const auto [residual, largest] = stepResidual(dt);
    double change = 0.0;
    for (std::size_t k = 0; k < cells; ++k) change = std::max(change, std::abs(iterate_[k] - solution_[k]));
    const double error_bound = margin > 0.0 ? residual / margin : std::numeric_limits<double>::infinity();
    if (std::min(error_bound, change) <= tolerance_ * largest || largest == 0.0) {
      p.velocity.swap(iterate_);
      p.shear_stress.swap(flux_);  // the fluxes of the accepted iterate (stepResidual)
      for (std::size_t f = 0; f <= cells; ++f)
        p.reynolds_stress[f] = rho * (1.0 - face_solid_fraction_[f]) * p.eddy_viscosity[f] * shear_rate_[f];
      return iteration;
    }
  }
  throw SimulationError("fluid_1d '" + name() + "': the eddy-viscosity iteration did not converge in " +
                        std::to_string(max_iterations_) + " iterations (step " + std::to_string(dt) + " s)");
}

// The largest |R_k| of the step's nonlinear balance at the iterate u (shear
// rate and eddy viscosity already at u), with R_k = m_k (u_k - u_k^old) / dt
// + beta_k u_k - m_k g sin(a) - s_k - (F_{k+1} - F_k) (s_k the drag source),
// and the largest |u_k|. The fluxes F = rho (1 - phi) (nu + nu_t) du/dz at the
// faces (0 at the free surface) are kept in flux_: the accepted iterate's
// shear stress.
std::pair<double, double> Fluid1D::stepResidual(double dt) {
  const FluidProfile& p = *profile_;
  const std::size_t cells = p.grid.cells();
  for (std::size_t f = 0; f < cells; ++f)
    flux_[f] = p.density * (1.0 - face_solid_fraction_[f]) * (p.kinematic_viscosity + p.eddy_viscosity[f]) *
               shear_rate_[f];
  flux_[cells] = 0.0;
  double residual = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < cells; ++k) {
    const double mass = cell_mass_[k], u = iterate_[k];
    const double r = mass / dt * (u - p.velocity[k]) + drag_rate_[k] * u - mass * driving_acceleration_ -
                     drag_source_[k] - (flux_[k + 1] - flux_[k]);
    residual = std::max(residual, std::abs(r));
    largest = std::max(largest, std::abs(u));
  }
  return {residual, largest};
}

double Fluid1D::bedShearStress() const {
  const FluidProfile& p = *profile_;
  return p.density * (1.0 - face_solid_fraction_[0]) * (p.kinematic_viscosity + p.eddy_viscosity[0]) * shear_rate_[0];
}

void Fluid1D::initialize(RunContext&) {
  if (hasInput("exchange")) exchange_ = &writableInput<DragExchange>("exchange");
  if (!hasInput("scene")) return;
  scene_ = &input<BedScene>("scene");
  if (!scene_->settled) throw std::logic_error("fluid_1d '" + name() + "': schedule the bed stage before the fluid");
  buildGrid(scene_->fixed_bottom, scene_->free_surface);
  log().info("fluid domain [{:.4g}, {:.4g}] m, {} cells", scene_->fixed_bottom, scene_->free_surface, cells_);
}

void Fluid1D::beginCouplingPeriod() {
  if (!exchange_ || exchange_->elapsed <= 0.0) return;
  profile_->solid_fraction = exchange_->solid_fraction;
  solid_fraction_terms_ready_ = false;
  seen_velocity_ = profile_->velocity;
  period_correction_.assign(drag_rate_.size(), 0.0);
  const double per_area_time = 1.0 / (exchange_->area * exchange_->elapsed);
  for (std::size_t k = 0; k < drag_rate_.size(); ++k) {
    drag_rate_[k] = exchange_->drag_coefficient[k] * per_area_time;
    drag_source_[k] = drag_rate_[k] * seen_velocity_[k] - exchange_->momentum[k] * per_area_time;
  }
}

// The implicit drag's departure from the grains' momentum over one fluid step.
void Fluid1D::endFluidStep(double dt) {
  if (!exchange_ || seen_velocity_.empty()) return;
  for (std::size_t k = 0; k < drag_rate_.size(); ++k) {
    const double extra = exchange_->area * dt * drag_rate_[k] * (profile_->velocity[k] - seen_velocity_[k]);
    exchange_->correction[k] += extra;
    period_correction_[k] += extra;
  }
}

void Fluid1D::endCouplingPeriod() {
  if (!exchange_ || seen_velocity_.empty()) return;
  double removed = 0.0;
  for (std::size_t k = 0; k < drag_rate_.size(); ++k) {
    removed += exchange_->momentum[k] + period_correction_[k];
  }
  exchange_->removed_total += removed;
  ledger_to_grains_ = exchange_->given_total - exchange_->held_back + exchange_->pendingCorrection();
  const double imbalance = exchange_->removed_total - ledger_to_grains_;
  largest_imbalance_ = std::max(largest_imbalance_, std::abs(imbalance) / std::max(std::abs(exchange_->removed_total), 1e-300));
  std::fill(exchange_->momentum.begin(), exchange_->momentum.end(), 0.0);
  std::fill(exchange_->drag_coefficient.begin(), exchange_->drag_coefficient.end(), 0.0);
  exchange_->elapsed = 0.0;
  seen_velocity_.clear();
}

// Advances the fluid over `span` in equal steps of at most fluid_time_step;
// `grains_feel_it`: what the implicit drag departs from is owed to the grains.
void Fluid1D::advanceOver(double span, bool grains_feel_it) {
  const auto steps = static_cast<std::int64_t>(std::ceil(span / fluid_time_step_ * (1.0 - 1e-12)));
  const double dt = span / static_cast<double>(steps);
  for (std::int64_t s = 0; s < steps; ++s) {
    last_iterations_ = advance(dt);
    if (grains_feel_it) endFluidStep(dt);
  }
}

// The first solve's spin-up: the fluid advances `held_bed_spinup` over the
// grains as the last period saw them (their drag coefficients, their
// momentum), as if they were held there. What it takes from them goes to the
// ground, not to the grains (no correction is owed), so the ledger of the
// coupled steps is unchanged; simulated time does not advance.
void Fluid1D::spinUpOverHeldBed() {
  spun_up_ = true;
  if (held_bed_spinup_ <= 0.0) return;
  advanceOver(held_bed_spinup_, false);
  log().info("the fluid was solved alone for {:.4g} s over the held bed: surface velocity {:.4g} m/s",
             held_bed_spinup_, profile_->velocity.back());
}

void Fluid1D::execute(RunContext& context) {
  const double period = context.nodeTimeStep();
  beginCouplingPeriod();
  if (!spun_up_) spinUpOverHeldBed();
  advanceOver(period, true);
  endCouplingPeriod();
  const double time = context.callEnd();
  series_->appendRow({time, profile_->velocity.back(), bedShearStress(), static_cast<double>(last_iterations_)});
  if (context.averagesOpen(time, average_start_))
    average_.add({&profile_->velocity, &profile_->solid_fraction, &profile_->eddy_viscosity, &profile_->reynolds_stress,
                  &profile_->shear_stress, &mixing_length_});
}

void Fluid1D::finalize(RunContext& context) {
  const FluidProfile& p = *profile_;
  auto& summary = context.summary();
  double driving = 0.0;
  for (std::size_t k = 0; k < p.grid.cells(); ++k)
    driving += p.density * (1.0 - p.solid_fraction[k]) * driving_acceleration_ * p.grid.height(k);
  summary["bed_shear_stress"] = bedShearStress();
  summary["driving_stress"] = driving;
  summary["shear_velocity"] = std::sqrt(std::abs(bedShearStress()) / p.density);
  summary["surface_velocity"] = p.velocity.back();
  summary["fluid_bottom"] = p.grid.bottom();  // the fluid's domain (m)
  summary["fluid_top"] = p.grid.top();
  if (exchange_) {
    summary["drag_momentum_to_grains"] = ledger_to_grains_;  // at the last coupling step
    summary["drag_momentum_from_fluid"] = exchange_->removed_total;
    summary["largest_momentum_imbalance"] = largest_imbalance_;
  }
  if (average_.samples() == 0) return;
  if (scene_) summary["theta_reynolds"] = reynoldsShields(average_.mean(3));
  OutputStore& output = context.output();
  output.writeDoubles(group_ + "/z", p.grid.centres(), "m");
  output.writeDoubles(group_ + "/u_fluid", average_.mean(0), "m/s");
  output.writeDoubles(group_ + "/phi_fluid", average_.mean(1), "1");
  output.writeDoubles(group_ + "/nu_t", facesToCentres(average_.mean(2)), "m^2/s");
  output.writeDoubles(group_ + "/reynolds_stress", facesToCentres(average_.mean(3)), "Pa");
  output.writeDoubles(group_ + "/fluid_shear_stress", facesToCentres(average_.mean(4)), "Pa");
  output.writeDoubles(group_ + "/mixing_length", facesToCentres(average_.mean(5)), "m");
  output.flush();
}

// YADE's diagnostic Shields number max_z R_xz / ((rho_p - rho_f) g cos(a) d_l).
double Fluid1D::reynoldsShields(const std::vector<double>& reynolds_stress) const {
  const double largest = *std::max_element(reynolds_stress.begin(), reynolds_stress.end());
  return largest / ((scene_->density - scene_->fluid_density) * scene_->gravity * std::cos(std::atan(scene_->slope)) *
                    scene_->d_large);
}

// The members a later coupling step depends on (one list for saving and restoring).
template <class Self, class Visit>
void Fluid1D::visitStateVectors(Self& self, Visit&& visit) {
  visit("drag_rate", self.drag_rate_);
  visit("drag_source", self.drag_source_);
  visit("seen_velocity", self.seen_velocity_);
  visit("period_correction", self.period_correction_);
  visit("shear_rate", self.shear_rate_);
  visit("face_solid_fraction", self.face_solid_fraction_);
}

void Fluid1D::saveState(const StateWriter& out) const {
  visitStateVectors(*this, [&out](const char* name, const auto& values) { out.put(name, values); });
  out.put("ledger_to_grains", ledger_to_grains_);
  out.put("largest_imbalance", largest_imbalance_);
  out.put("last_iterations", static_cast<std::int64_t>(last_iterations_));
  out.put("spun_up", static_cast<std::int64_t>(spun_up_));
  average_.save(out.group("average"));
}

void Fluid1D::restoreState(const StateReader& in, RunContext&) {
  visitStateVectors(*this, [&in](const char* name, auto& values) { in.get(name, values); });
  ledger_to_grains_ = in.getDouble("ledger_to_grains");
  largest_imbalance_ = in.getDouble("largest_imbalance");
  last_iterations_ = static_cast<int>(in.getInt("last_iterations"));
  spun_up_ = !in.has("spun_up") || in.getInt("spun_up") != 0;  // an older checkpoint: its run had started
  average_.restore(in.group("average"));
  solid_fraction_terms_ready_ = false;  // the mixing length is not saved: prepared again from the restored phi
}

void registerStageFluid1D(Registrar& registrar) { registerType<Fluid1D>(registrar); }

}  // namespace bedload::plugins
