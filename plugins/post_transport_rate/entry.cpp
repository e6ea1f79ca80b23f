#include "bedload/core/plugin_api.hpp"
#include "transport_rate.hpp"

BEDLOAD_PLUGIN("post_transport_rate", "1.0.0", bedload::plugins::registerTransportRate)
