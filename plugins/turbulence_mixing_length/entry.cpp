#include "bedload/core/plugin_api.hpp"
#include "mixing_length.hpp"

BEDLOAD_PLUGIN("turbulence_mixing_length", "1.0.0", bedload::plugins::registerMixingLengthModels)
