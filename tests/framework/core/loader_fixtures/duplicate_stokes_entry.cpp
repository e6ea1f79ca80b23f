#include "bedload/core/plugin_api.hpp"

namespace bedload::test_plugins {
void registerDuplicateStokes(Registrar& registrar);
}

BEDLOAD_PLUGIN("duplicate_stokes", "0.0.1", bedload::test_plugins::registerDuplicateStokes)
