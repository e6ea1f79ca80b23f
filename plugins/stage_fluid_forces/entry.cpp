#include "bedload/core/plugin_api.hpp"
#include "fluid_forces.hpp"

BEDLOAD_PLUGIN("stage_fluid_forces", "1.0.0", bedload::plugins::registerStageFluidForces)
