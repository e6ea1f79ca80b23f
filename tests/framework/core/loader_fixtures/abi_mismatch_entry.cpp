// A plugin whose manifest claims another framework ABI: the loader must refuse it.
#include "bedload/core/plugin_api.hpp"

namespace bedload::test_plugins {
void registerNothing(Registrar&);

const PluginManifest* wrongAbiManifest() {
  static const PluginManifest manifest{kManifestVersion, "abi_mismatch", "0.0.1",
                                       AbiFingerprint{kFrameworkAbi + 1, BEDLOAD_COMPILER_ID,
                                                      currentAbiFingerprint().cxx11_string_abi,
                                                      currentAbiFingerprint().eigen_max_align_bytes,
                                                      currentAbiFingerprint().eigen_max_static_align_bytes},
                                       &registerNothing};
  return &manifest;
}
}  // namespace bedload::test_plugins

BOOST_DLL_ALIAS(bedload::test_plugins::wrongAbiManifest, bedload_plugin_manifest)
