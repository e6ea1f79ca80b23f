#include "bedload/core/plugin_api.hpp"
#include "settling_sphere.hpp"

BEDLOAD_PLUGIN("stage_settling_sphere", "1.0.0", bedload::plugins::registerStageSettlingSphere)
