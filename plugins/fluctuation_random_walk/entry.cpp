#include "bedload/core/plugin_api.hpp"
#include "random_walk.hpp"

BEDLOAD_PLUGIN("fluctuation_random_walk", "1.0.0", bedload::plugins::registerFluctuationRandomWalk)
