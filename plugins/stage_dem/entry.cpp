#include "bedload/core/plugin_api.hpp"
#include "dem_stage.hpp"

BEDLOAD_PLUGIN("stage_dem", "1.0.0", bedload::plugins::registerStageDem)
