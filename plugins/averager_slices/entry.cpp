#include "bedload/core/plugin_api.hpp"
#include "slice_averager.hpp"

BEDLOAD_PLUGIN("averager_slices", "1.0.0", bedload::plugins::registerSliceAveragers)
