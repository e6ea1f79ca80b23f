#include "bedload/core/plugin_api.hpp"
#include "surface_diameter.hpp"

BEDLOAD_PLUGIN("post_surface_diameter", "1.0.0", bedload::plugins::registerSurfaceDiameter)
