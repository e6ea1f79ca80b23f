// The real loader (dlopen through Boost.DLL): a shipped plugin loads and its
// objects keep working; a wrong ABI fingerprint, a duplicate type name, and a
// missing library are refused with the file and the folders searched.
#include <gtest/gtest.h>

#include "bedload/core/diagnostics.hpp"
#include "bedload/core/plugin_loader.hpp"
#include "bedload/interfaces/drag_closure.hpp"

namespace bedload {
namespace {

const std::filesystem::path kTestPlugins = BEDLOAD_TEST_PLUGIN_DIR;
const std::filesystem::path kBuildPlugins = BEDLOAD_BUILD_PLUGIN_DIR;

std::string loadError(PluginLoader& loader, const std::filesystem::path& file, Registry& registry) {
  try {
    loader.loadFile(file, registry);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoader, LoadsAShippedPluginAndCreatesObjects) {
  Registry registry;
  PluginLoader loader;
  const LoadedPlugin plugin = loader.loadFile(kBuildPlugins / "libbedload_drag_stokes.so", registry);
  EXPECT_EQ(plugin.name, "drag_stokes");
  const TypeInfo* info = registry.find(Kind::DragClosure, "stokes");
  ASSERT_NE(info, nullptr);
  EXPECT_NE(info->origin.find("libbedload_drag_stokes.so"), std::string::npos);
  ParamSet params;
  params.set("hindrance_exponent", 0.0);
  std::shared_ptr<Component> object(info->factory(params).release());
  auto* drag = dynamic_cast<DragClosure*>(object.get());
  ASSERT_NE(drag, nullptr) << "interface type information is shared across the library boundary";
  EXPECT_NEAR(drag->dragFactor(0.01, 1e-4, 0.0, {1000.0, 1e-6}), 3.0 * M_PI * 1e-3 * 1e-4, 1e-18);
  EXPECT_EQ(loader.loadFile(kBuildPlugins / "libbedload_drag_stokes.so", registry).name, "drag_stokes")
      << "loading the same file again is a no-op";
}

TEST(PluginLoader, RefusesAWrongAbiFingerprint) {
  Registry registry;
  PluginLoader loader;
  const std::string error = loadError(loader, kTestPlugins / "libbedload_abi_mismatch.so", registry);
  EXPECT_NE(error.find("was built for another framework: framework ABI"), std::string::npos) << error;
  EXPECT_NE(error.find("libbedload_abi_mismatch.so"), std::string::npos) << error;
  EXPECT_TRUE(registry.all().empty());
}

TEST(PluginLoader, RefusesADuplicateTypeName) {
  Registry registry;
  PluginLoader loader;
  loader.loadFile(kBuildPlugins / "libbedload_drag_stokes.so", registry);
  const std::string error = loadError(loader, kTestPlugins / "libbedload_duplicate_stokes.so", registry);
  EXPECT_NE(error.find("duplicate drag_closure type 'stokes'"), std::string::npos) << error;
  EXPECT_NE(error.find("libbedload_duplicate_stokes.so"), std::string::npos) << error;
}

TEST(PluginLoader, MissingPluginNamesTheFoldersSearched) {
  Registry registry;
  PluginLoader loader(kTestPlugins);
  try {
    loader.load("no_such_plugin", registry);
    FAIL() << "a missing plugin was accepted";
  } catch (const PluginError& e) {
    const std::string error = e.what();
    EXPECT_NE(error.find("no libbedload_no_such_plugin.so in"), std::string::npos) << error;
    EXPECT_NE(error.find(kTestPlugins.string()), std::string::npos) << error;
  }
}

TEST(PluginLoader, SearchesTheWorkflowFolderFirst) {
  PluginLoader loader("/some/workflow/dir");
  ASSERT_FALSE(loader.searchPath().empty());
  EXPECT_EQ(loader.searchPath().front(), "/some/workflow/dir");
  EXPECT_EQ(loader.searchPath().back().filename(), "plugins");
}

}  // namespace
}  // namespace bedload
