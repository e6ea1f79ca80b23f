// The test node types as a plugin, for the bad-input corpus (port type
// mismatch, unlagged cycle) that must go through the real loader.
#include "bedload/core/plugin_api.hpp"
#include "support/test_types.hpp"

BEDLOAD_PLUGIN("test_nodes", "0.0.1", bedload::test::registerTestNodes)
