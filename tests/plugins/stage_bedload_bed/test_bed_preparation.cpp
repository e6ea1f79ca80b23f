// The paper's bed preparation (bedload_bed).
//  - Particle counts and volumes per class follow the layer rule
//    count_i = phi_max L^2 N_i d_i / (pi d_i^3 / 6) exactly (rounded), with
//    N_s = (H - N_l d_l) / d_s and H from the theta rule.
//  - The settled bed's top lies H above the top of the rough bottom within
//    half a small diameter, and z = 0 is that top.
//  - A second run with the same parameters and seed reuses the saved bed:
//    bit-identical particles.
//  - The size the stage plans before building (the scene-size guard's figure)
//    is the built bed's to within the rounding of the two classes' counts.
//  - The nominal top is the fixed spheres' mean centre + d_f/2 + N_s d_s + N_l d_l
//    to the last digits, and the free surface lies h_w above the top that
//    water_depth_from names.
//  - A cached bed with a flipped byte or cut short is settled again (the same
//    bed, bit for bit) and replaced, not reused.
//  - The authors' damped rain (settle_damping 0.2) leaves a looser bed: its
//    measured top lies further above the nominal one than the undamped rain's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "bedload/runtime/simulation.hpp"
#include "contact_spring_dashpot/linear_spring_dashpot.hpp"
#include "stage_bedload_bed/bedload_bed.hpp"
#include "support/runs.hpp"

namespace bedload {
namespace {

struct BedRun {
  Particles particles;
  nlohmann::json summary;
};

BedRun prepare(const test::TempDir& dir, const std::string& run_name, const std::string& bed_params = "") {
  const std::string text = R"(format: bedload-workflow/1
physics: {slope: 0.1}
components:
  contacts: {kind: contact_law, type: linear_spring_dashpot}
  bed: {kind: stage, type: bedload_bed, params: {contact_law: contacts, n_large_layers: 1.0, bed_height: 3.0,
        domain_length: 9.0)" + bed_params + R"(}}
schedule:
  - {at: start, run: [bed]}
run: {time_step: 1.0e-3, end_time: 1.0e-3, seed: 4}
)";
  const auto run = test::runWorkflowText(dir, text, {plugins::registerContactSpringDashpot, plugins::registerBedloadBed},
                                         std::filesystem::path("runs") / run_name);
  EXPECT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  const Node& bed = run.node("bed");
  const Particles& particles = *std::dynamic_pointer_cast<Particles>(bed.output("particles"));
  EXPECT_NEAR(bed.plannedSize().particles, static_cast<double>(particles.size()), 1.0)
      << "the scene-size guard's plan against the built bed";
  return {particles, run.result.summary};
}

TEST(BedPreparation, CountsHeightAndReuse) {
  test::TempDir dir;
  const BedRun first = prepare(dir, "first");
  const Particles& bed = first.particles;
  const double d_s = 3.0e-3, d_l = 6.0e-3, length = 9.0 * d_s, height = 3.0 * d_l;
  const double n_s = (height - d_l) / d_s;
  std::size_t small = 0, large = 0;
  double small_volume = 0.0, large_volume = 0.0;
  for (std::size_t i = 0; i < bed.size(); ++i) {
    const auto& particle_class = bed.classes[static_cast<std::size_t>(bed.class_index[i])];
    if (particle_class.name == "small") ++small, small_volume += particle_class.volume();
    if (particle_class.name == "large") ++large, large_volume += particle_class.volume();
  }
  const auto expected = [&](double layers, double d) {
    return static_cast<std::size_t>(std::llround(0.61 * length * length * layers * d / (std::numbers::pi * d * d * d / 6.0)));
  };
  EXPECT_EQ(small, expected(n_s, d_s));
  EXPECT_EQ(large, expected(1.0, d_l));
  EXPECT_NEAR(small_volume, static_cast<double>(expected(n_s, d_s)) * std::numbers::pi * std::pow(d_s, 3) / 6.0, 1e-18);
  EXPECT_NEAR(large_volume, static_cast<double>(expected(1.0, d_l)) * std::numbers::pi * std::pow(d_l, 3) / 6.0, 1e-18);

  // Height: the top (now z = 0) above the mean top of the fixed rough bottom.
  double bottom_top = 0.0;
  std::size_t fixed = 0;
  for (std::size_t i = 0; i < bed.size(); ++i)
    if (bed.fixed[i]) bottom_top += bed.position(2, static_cast<Eigen::Index>(i)) + bed.radius[i], ++fixed;
  bottom_top /= static_cast<double>(fixed);
  EXPECT_NEAR(0.0 - bottom_top, height, 0.5 * d_s);
  EXPECT_FALSE(first.summary.at("bed_reused").get<bool>());

  const BedRun second = prepare(dir, "second");
  EXPECT_TRUE(second.summary.at("bed_reused").get<bool>());
  EXPECT_EQ(second.particles.position, bed.position);  // bit-identical
}

TEST(BedPreparation, TheFreeSurfaceLiesTheWaterDepthAboveTheNamedTop) {
  test::TempDir dir;
  const BedRun measured = prepare(dir, "measured");
  const BedRun nominal = prepare(dir, "nominal", ", water_depth_from: nominal_top");
  EXPECT_TRUE(nominal.summary.at("bed_reused").get<bool>()) << "the convention does not change the bed";
  const Particles& bed = measured.particles;
  const double d_s = 3.0e-3, d_l = 6.0e-3;
  double centres = 0.0;
  std::size_t fixed = 0;
  for (std::size_t i = 0; i < bed.size(); ++i)
    if (bed.fixed[i]) centres += bed.position(2, static_cast<Eigen::Index>(i)), ++fixed;
  const double expected_top = centres / static_cast<double>(fixed) + 0.5 * d_s + (3.0 * d_l - d_l) + d_l;
  const double top = measured.summary.at("nominal_bed_top").get<double>();
  EXPECT_NEAR(top, expected_top, 1e-12);
  const double depth = measured.summary.at("h_w").get<double>();
  EXPECT_NEAR(measured.summary.at("free_surface").get<double>(), depth, 1e-15);
  EXPECT_NEAR(nominal.summary.at("free_surface").get<double>(), top + depth, 1e-15);
  EXPECT_EQ(nominal.summary.at("water_depth_from"), "nominal_top");
}

TEST(BedPreparation, TheAuthorsDampedRainLeavesALooserBed) {
  test::TempDir dir;
  const double d_l = 6.0e-3;
  const double undamped = -prepare(dir, "undamped").summary.at("nominal_bed_top").get<double>() / d_l;
  const double damped = -prepare(dir, "damped", ", settle_damping: 0.2").summary.at("nominal_bed_top").get<double>() / d_l;
  EXPECT_GT(damped, undamped + 0.05) << "measured top above the nominal one, in d_l: " << damped << " damped, "
                                     << undamped << " undamped";
}

TEST(BedPreparation, ADamagedCachedBedIsSettledAgain) {
  test::TempDir dir;
  const BedRun original = prepare(dir, "original");
  const auto cached = [&] {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "runs" / "bed_cache"))
      if (entry.path().extension() == ".bin") files.push_back(entry.path());
    EXPECT_EQ(files.size(), 1u);
    return files.front();
  }();
  const auto size = std::filesystem::file_size(cached);
  const auto damage = [&](const std::string& how) {
    if (how == "flip") {
      std::fstream file(cached, std::ios::in | std::ios::out | std::ios::binary);
      file.seekg(static_cast<std::streamoff>(size / 2));
      char byte = 0;
      file.read(&byte, 1);
      byte = static_cast<char>(byte ^ 0x10);
      file.seekp(static_cast<std::streamoff>(size / 2));
      file.write(&byte, 1);
    } else {
      std::filesystem::resize_file(cached, size - 8);
    }
  };
  for (const std::string how : {"flip", "cut"}) {
    damage(how);
    const BedRun again = prepare(dir, "after_" + how);
    EXPECT_FALSE(again.summary.at("bed_reused").get<bool>()) << how;
    EXPECT_EQ(again.particles.position, original.particles.position) << how << ": the same bed, settled again";
    EXPECT_EQ(std::filesystem::file_size(cached), size) << how << ": the cache entry is replaced";
    EXPECT_TRUE(prepare(dir, "reuse_" + how).summary.at("bed_reused").get<bool>()) << how;
  }
}

TEST(BedPreparation, HeightRuleOfThePaper) {
  EXPECT_EQ(plugins::BedloadBed::heightRule(0.45), 8.5);
  EXPECT_EQ(plugins::BedloadBed::heightRule(0.5), 8.5);
  EXPECT_EQ(plugins::BedloadBed::heightRule(0.6), 10.5);
  EXPECT_EQ(plugins::BedloadBed::heightRule(0.9), 16.5);
}

}  // namespace
}  // namespace bedload
