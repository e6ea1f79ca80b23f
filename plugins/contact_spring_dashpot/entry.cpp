#include "bedload/core/plugin_api.hpp"
#include "linear_spring_dashpot.hpp"

BEDLOAD_PLUGIN("contact_spring_dashpot", "1.0.0", bedload::plugins::registerContactSpringDashpot)
