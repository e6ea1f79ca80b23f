// The registry: lookup by kind, duplicate names refused.
#include <gtest/gtest.h>

#include "bedload/core/diagnostics.hpp"
#include "drag_stokes/stokes_drag.hpp"
#include "support/test_types.hpp"

namespace bedload {
namespace {

TEST(Registry, FindsTypesByKind) {
  Registry registry = test::testRegistry();
  EXPECT_NE(registry.find(Kind::Stage, "counter"), nullptr);
  EXPECT_EQ(registry.find(Kind::Averager, "counter"), nullptr) << "same name, other kind";
  EXPECT_NE(registry.find(Kind::PostProcessor, "series_writer"), nullptr);
  EXPECT_EQ(registry.find(Kind::Stage, "counter")->origin, "built-in");
}

TEST(Registry, DuplicateTypeNameIsRefused) {
  Registry registry;
  plugins::registerDragStokes(registry);
  try {
    plugins::registerDragStokes(registry);
    FAIL() << "a second 'stokes' drag closure was accepted";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate drag_closure type 'stokes'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bedload
