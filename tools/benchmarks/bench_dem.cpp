// bedload_bench: DEM throughput on the paper's settled bidisperse bed.
//
// Scene: 3 mm under 6 mm spheres (N_l = 2 large layers, bed height 8.5 d_l,
// the rest small), 90 mm x 90 mm periodic box, rough fixed bottom, slope 10 %,
// e_n = 0.5, mu_g = 0.4, rigid-grain stiffness k_n = 1e4 P_max d with
// P_max = (rho_p - rho_f) phi_max g cos(a) H -- about 14,000 mobile grains.
// The bed is rained and settled once (dry, at 0.2 t_c per step) and cached in
// the cache folder; then, for each thread count, a warm-up and a timed run of
// `--steps` steps at 0.1 t_c print particle-steps per second.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include "bedload/core/params.hpp"
#include "bedload/dem/engine.hpp"
#include "bedload/beds/packing.hpp"
#include "contact_spring_dashpot/linear_spring_dashpot.hpp"

namespace {

using namespace bedload;

struct Scene {
  Particles particles;
  std::shared_ptr<plugins::LinearSpringDashpot> law;
  DemSettings settings;
  double contact_time = 0.0;
};

Scene makeScene(double n_large_layers) {
  Scene scene;
  BedLayers bed;
  bed.n_large_layers = n_large_layers;
  bed.n_small_layers = (8.5 * bed.d_large - n_large_layers * bed.d_large) / bed.d_small;
  scene.particles.box = {0.09, 0.09};
  const double slope = 0.1, g = 9.81, rho_f = 1000.0;
  const BedClasses classes = addBedClasses(scene.particles, bed);
  std::mt19937_64 generator(1);
  placeLooseBed(scene.particles, bed, classes, generator);
  ParamSet params;
  params.set("restitution", 0.5);
  params.set("friction", 0.4);
  params.set("stiffness_rule", std::string("rigid_grain"));
  params.set("stiffness_ratio", 1.0e4);
  params.set("max_pressure", 0.0);
  params.set("gravity", g);
  params.set("slope", slope);
  params.set("fluid_density", rho_f);
  params.set("normal_stiffness", 1.0);
  params.set("tangential_ratio", 0.5);
  scene.law = std::make_shared<plugins::LinearSpringDashpot>(params);
  scene.law->prepare(scene.particles);
  scene.settings.gravity = slopeGravity(g * (1.0 - rho_f / bed.density), slope);  // buoyant weight, no fluid flow
  scene.settings.skin = 0.3 * bed.d_small;
  scene.contact_time = smallestContactTime(scene.particles, *scene.law, 1.0);  // the dem stage's impact_velocity
  return scene;
}

void settle(Scene& scene) {
  DemEngine engine(scene.particles, scene.law, scene.settings);
  engine.initialize();
  const double dt = 0.2 * scene.contact_time;
  const auto steps = static_cast<std::int64_t>(0.6 / dt);
  for (std::int64_t step = 1; step <= steps; ++step) engine.step(dt, step);
  std::cout << "settled: kinetic energy " << scene.particles.kineticEnergy() << " J after 0.6 s\n";
}

bool load(Particles& particles, const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  in.read(reinterpret_cast<char*>(particles.position.data()),
          static_cast<std::streamsize>(sizeof(double) * static_cast<std::size_t>(particles.position.size())));
  particles.velocity.setZero();
  particles.angular_velocity.setZero();
  return static_cast<bool>(in);
}

void save(const Particles& particles, const std::filesystem::path& file) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(particles.position.data()),
            static_cast<std::streamsize>(sizeof(double) * static_cast<std::size_t>(particles.position.size())));
}

void time(Scene& scene, int threads, std::int64_t steps) {
  omp_set_num_threads(threads);
  Particles particles = scene.particles;
  DemEngine engine(particles, scene.law, scene.settings);
  engine.initialize();
  const double dt = 0.1 * scene.contact_time;
  for (std::int64_t step = 1; step <= steps / 10; ++step) engine.step(dt, step);  // warm-up
  const auto rebuilds_before = engine.neighbours().rebuildCount();
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t step = 1; step <= steps; ++step) engine.step(dt, step);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto mobile = static_cast<double>(particles.mobileCount());
  std::cout << threads << " thread(s): " << steps << " steps of " << dt << " s in " << seconds << " s: "
            << static_cast<double>(steps) / seconds << " steps/s, " << mobile * static_cast<double>(steps) / seconds
            << " particle-steps/s; " << engine.contacts().touching << " contacts, "
            << engine.neighbours().rebuildCount() - rebuilds_before << " neighbour rebuilds, max overlap "
            << engine.contacts().max_overlap_ratio << " d\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("DEM throughput on the paper's settled bidisperse bed");
  std::int64_t steps = 2000;
  double n_large_layers = 2.0;
  std::vector<int> threads{1, 2};
  std::filesystem::path cache = "build/bench_cache";
  app.add_option("--steps", steps, "timed steps per thread count")->check(CLI::PositiveNumber);
  app.add_option("--large-layers", n_large_layers, "N_l of the bed (0: all small)")->check(CLI::NonNegativeNumber);
  app.add_option("--threads", threads, "thread counts to time");
  app.add_option("--cache", cache, "folder of settled beds");
  CLI11_PARSE(app, argc, argv);

  Scene scene = makeScene(n_large_layers);
  std::cout << "scene: " << scene.particles.mobileCount() << " mobile and "
            << scene.particles.size() - scene.particles.mobileCount() << " fixed spheres, P_max "
            << scene.law->maxPressure() << " Pa, t_c " << scene.contact_time << " s\n";
  const auto file = cache / ("bidisperse_nl" + std::to_string(n_large_layers) + ".bin");
  if (!load(scene.particles, file)) {
    settle(scene);
    save(scene.particles, file);
  }
  for (const int count : threads) time(scene, count, steps);
}
