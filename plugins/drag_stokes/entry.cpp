#include "bedload/core/plugin_api.hpp"
#include "stokes_drag.hpp"

BEDLOAD_PLUGIN("drag_stokes", "1.0.0", bedload::plugins::registerDragStokes)
