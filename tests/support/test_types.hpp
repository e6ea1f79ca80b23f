// Small node types for graph and schedule tests: a counter source, a relay
// and a sink on `time_series` ports, and a source of another port type.
#pragma once

#include "bedload/core/registry.hpp"

namespace bedload::test {

// Registers the test types (also the test plugin `test_nodes`).
void registerTestNodes(Registrar& registrar);
// Registers the built-in types and the test types.
Registry testRegistry();

}  // namespace bedload::test
