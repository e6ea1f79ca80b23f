#include "bedload/core/plugin_api.hpp"
#include "granular_bed.hpp"

BEDLOAD_PLUGIN("stage_granular_bed", "1.0.0", bedload::plugins::registerGranularBed)
