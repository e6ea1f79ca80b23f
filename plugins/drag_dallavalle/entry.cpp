#include "bedload/core/plugin_api.hpp"
#include "dallavalle_drag.hpp"

BEDLOAD_PLUGIN("drag_dallavalle", "1.0.0", bedload::plugins::registerDragDallavalle)
