// Internal to the workflow loader: the `physics:` block (see physics.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "loader_context.hpp"

namespace bedload::detail {

// Reads `physics:` (and --set physics.NAME=VALUE) into Workflow::physics.
void readPhysics(LoaderContext& context, const YAML::Node& root);
// The block's value of a scene constant (density_ratio derived), if it states it.
std::optional<double> physicsValue(const Workflow& workflow, const std::string& name);
// "physics.slope at FILE:LINE:COL", for messages.
std::string physicsOrigin(const Workflow& workflow, const std::string& name);

// One component parameter that mirrors a scene constant the block does not state.
struct SceneConstantUse {
  std::string constant, path, origin;  // origin: "written at ..." or "the default"
  double value;
  SourceLocation where;
};
// Reports each pair of uses of one constant with different values.
void checkSceneAgreement(LoaderContext& context, const std::vector<SceneConstantUse>& uses);

}  // namespace bedload::detail
