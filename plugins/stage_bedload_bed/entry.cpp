#include "bedload/core/plugin_api.hpp"
#include "bedload_bed.hpp"

BEDLOAD_PLUGIN("stage_bedload_bed", "1.0.0", bedload::plugins::registerBedloadBed)
