// Surface diameter against a hand integral: slices of 1 mm from -10.5 mm (slice
// 10 straddles z = 0 by half), phi_s = 0.3 in slices 0-12 and phi_l = 0.2 in
// slices 0-15, i.e. 2.5 mm and 5.5 mm above z = 0: d_surf = (7.5e-4 d_s + 1.1e-3 d_l)
// / 1.85e-3 and dbar_surf = 1.1e-3 / 1.85e-3; a 2 % change of either integral
// moves dbar by 0.8 %.
#include <gtest/gtest.h>

#include "bedload/runtime/run_context.hpp"
#include "post_surface_diameter/surface_diameter.hpp"
#include "support/runs.hpp"

namespace bedload {
namespace {

TEST(SurfaceDiameter, MeanDiameterAboveTheBedTop) {
  auto profiles = std::make_shared<Profiles>();
  profiles->grid = Grid1D::slices(-0.0105, 1.0e-3, 20);  // slice 10 spans -0.5 mm .. 0.5 mm
  const std::size_t small = profiles->addColumn("phi_small", "1"), large = profiles->addColumn("phi_large", "1");
  for (std::size_t k = 0; k < 20; ++k) {
    profiles->values(small)[k] = k <= 12 ? 0.3 : 0.0;
    profiles->values(large)[k] = k <= 15 ? 0.2 : 0.0;
  }
  ParamSet params;
  params.set("d_small", 3.0e-3);
  params.set("d_large", 6.0e-3);
  params.set("small_class", std::string("small"));
  params.set("large_class", std::string("large"));
  params.set("average_start", 0.0);
  plugins::SurfaceDiameter node(params);
  node.connectInput("profiles", profiles);
  test::NodeContext node_context;
  RunContext& context = node_context.get();
  node.execute(context);
  node.execute(context);  // the mean of identical samples is the sample
  node.finalize(context);
  const double small_part = 0.3 * 2.5e-3, large_part = 0.2 * 5.5e-3;
  EXPECT_NEAR(context.summary().at("dsurf").get<double>(),
              (small_part * 3.0e-3 + large_part * 6.0e-3) / (small_part + large_part), 1e-15);
  EXPECT_NEAR(context.summary().at("dsurf_bar").get<double>(), large_part / (small_part + large_part), 1e-12);
}

}  // namespace
}  // namespace bedload
