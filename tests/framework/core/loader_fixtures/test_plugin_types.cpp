// A harmless type for the ABI-mismatch test plugin (never registered: the
// loader refuses the library before calling its registration).
#include "bedload/core/registry.hpp"

namespace bedload::test_plugins {

void registerNothing(Registrar&) {}

}  // namespace bedload::test_plugins
