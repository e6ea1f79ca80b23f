// The plugin entry point. A plugin library exports exactly one symbol,
// `bedload_plugin_manifest` (a Boost.DLL alias), returning its manifest: name,
// version, ABI fingerprint and a registration function. The host refuses a
// library whose fingerprint differs from its own.
//
// In a plugin:   BEDLOAD_PLUGIN("drag_dallavalle", "1.0.0", registerDragDallavalle)
#pragma once

#include <Eigen/Core>
#include <boost/config.hpp>
#include <boost/dll/alias.hpp>
#include <cstdint>
#include <string>

#include "bedload/core/export.hpp"
#include "bedload/core/registry.hpp"
#include "bedload/version.hpp"

namespace bedload {

// Plain data, readable whatever the plugin's ABI, so that a mismatch can be reported.
struct AbiFingerprint {
  std::uint32_t framework_abi;
  const char* compiler;  // compiler id and major version, e.g. "GCC 12"
  std::uint32_t cxx11_string_abi;
  std::uint32_t eigen_max_align_bytes;
  std::uint32_t eigen_max_static_align_bytes;
};

struct PluginManifest {
  std::uint32_t manifest_version;
  const char* name;
  const char* version;
  AbiFingerprint abi;
  void (*register_types)(Registrar&);
};

inline constexpr std::uint32_t kManifestVersion = 1;

#define BEDLOAD_STRINGIFY_DETAIL(x) #x
#define BEDLOAD_STRINGIFY(x) BEDLOAD_STRINGIFY_DETAIL(x)
#if defined(__clang__)
#define BEDLOAD_COMPILER_ID "Clang " BEDLOAD_STRINGIFY(__clang_major__)
#elif defined(__GNUC__)
#define BEDLOAD_COMPILER_ID "GCC " BEDLOAD_STRINGIFY(__GNUC__)
#else
#define BEDLOAD_COMPILER_ID "unknown"
#endif

// The fingerprint of the code that includes this header.
constexpr AbiFingerprint currentAbiFingerprint() {
  return {kFrameworkAbi, BEDLOAD_COMPILER_ID, static_cast<std::uint32_t>(_GLIBCXX_USE_CXX11_ABI),
          static_cast<std::uint32_t>(EIGEN_MAX_ALIGN_BYTES), static_cast<std::uint32_t>(EIGEN_MAX_STATIC_ALIGN_BYTES)};
}

// Empty when compatible, else what differs.
BEDLOAD_API std::string abiMismatch(const AbiFingerprint& host, const AbiFingerprint& plugin);
BEDLOAD_API std::string describe(const AbiFingerprint& fingerprint);

}  // namespace bedload

#define BEDLOAD_PLUGIN(NAME, VERSION, REGISTER_FUNCTION)                                              \
  namespace bedload_plugin_entry {                                                                    \
  const ::bedload::PluginManifest* manifest() {                                                       \
    static const ::bedload::PluginManifest instance{::bedload::kManifestVersion, NAME, VERSION,         \
                                                    ::bedload::currentAbiFingerprint(), &REGISTER_FUNCTION}; \
    return &instance;                                                                                 \
  }                                                                                                   \
  }                                                                                                   \
  BOOST_DLL_ALIAS(bedload_plugin_entry::manifest, bedload_plugin_manifest)
