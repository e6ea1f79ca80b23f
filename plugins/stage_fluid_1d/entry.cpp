#include "bedload/core/plugin_api.hpp"
#include "fluid_1d.hpp"

BEDLOAD_PLUGIN("stage_fluid_1d", "1.0.0", bedload::plugins::registerStageFluid1D)
