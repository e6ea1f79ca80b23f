// Registers a second drag closure named 'stokes': loading it beside
// drag_stokes must be refused as a duplicate type name.
#include "drag_stokes/stokes_drag.hpp"

namespace bedload::test_plugins {

void registerDuplicateStokes(Registrar& registrar) { plugins::registerDragStokes(registrar); }

}  // namespace bedload::test_plugins
