#include "bedload/core/plugin_api.hpp"
#include "hertz_mindlin.hpp"

BEDLOAD_PLUGIN("contact_hertz_mindlin", "1.0.0", bedload::plugins::registerContactHertzMindlin)
