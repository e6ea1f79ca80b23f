#include "bedload/core/plugin_api.hpp"
#include "mobility_comparison.hpp"
#include "predictive_mobility.hpp"

namespace bedload::plugins {

void registerMobilityAnalysis(Registrar& registrar) {
  registerPredictiveMobility(registrar);
  registerMobilityComparison(registrar);
}

}  // namespace bedload::plugins

BEDLOAD_PLUGIN("post_predictive_model", "1.0.0", bedload::plugins::registerMobilityAnalysis)
