#include "bedload/core/plugin_api.hpp"
#include "predictive_mobility.hpp"

BEDLOAD_PLUGIN("post_predictive_model", "1.0.0", bedload::plugins::registerPredictiveMobility)
