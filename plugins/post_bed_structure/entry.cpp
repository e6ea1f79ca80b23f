#include "bed_structure.hpp"
#include "bedload/core/plugin_api.hpp"

BEDLOAD_PLUGIN("post_bed_structure", "1.0.0", bedload::plugins::registerBedStructure)
