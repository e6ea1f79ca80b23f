// Loads plugin libraries through Boost.DLL and registers their types.
// Search order for a plugin named in a workflow: the workflow's folder,
// each folder of BEDLOAD_PLUGIN_PATH (colon-separated), then the plugin folder
// of the build or install tree (`<bin>/../lib/bedload/plugins`).
// A plugin `NAME` is the file `libbedload_NAME.so`; a name with a '/' or
// ending in `.so` is a path (relative to the workflow's folder).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bedload/core/export.hpp"
#include "bedload/core/registry.hpp"

namespace bedload {

class BEDLOAD_API PluginLoader {
 public:
  // `workflow_dir` may be empty (no workflow, e.g. `bedload plugins`).
  explicit PluginLoader(std::filesystem::path workflow_dir = {});

  const std::vector<std::filesystem::path>& searchPath() const { return search_path_; }
  // Finds, loads and registers one plugin; throws PluginError naming the file
  // and the folders searched. Loading a file the registry has already is a no-op.
  LoadedPlugin load(const std::string& name_or_path, Registry& registry);
  // Loads a library file directly.
  LoadedPlugin loadFile(const std::filesystem::path& file, Registry& registry);
  // Loads every plugin library found in the search path (first of each name wins).
  std::vector<LoadedPlugin> loadAll(Registry& registry);

  static std::string fileNameFor(const std::string& plugin_name);
  static std::filesystem::path builtinPluginDir();

 private:
  std::filesystem::path locate(const std::string& name_or_path) const;

  std::filesystem::path workflow_dir_;
  std::vector<std::filesystem::path> search_path_;
};

}  // namespace bedload
