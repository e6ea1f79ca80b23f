#include "bedload/core/plugin_loader.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <dlfcn.h>
#include <set>

#include "bedload/core/diagnostics.hpp"
#include "bedload/core/plugin_api.hpp"

namespace bedload {

namespace fs = std::filesystem;

namespace {
// Whether `file` exists (as fs::exists), without throwing: a name the file system
// cannot hold (too long, say) does not exist.
bool pathExists(const fs::path& file) {
  std::error_code error;
  return fs::exists(file, error);
}

constexpr const char* kPrefix = "libbedload_";
constexpr const char* kSuffix = ".so";

std::vector<fs::path> environmentPluginPath() {
  std::vector<fs::path> folders;
  const char* value = std::getenv("BEDLOAD_PLUGIN_PATH");
  if (value == nullptr) return folders;
  std::string text = value;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(':', start), text.size());
    if (end > start) folders.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return folders;
}

std::string searchedText(const std::vector<fs::path>& folders) {
  std::vector<std::string> names;
  for (const auto& folder : folders) names.push_back(folder.string());
  return joinNames(names);
}

// The dynamic loader's own explanation (missing symbol, wrong architecture, ...).
std::string dynamicLoaderError(const fs::path& file) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle != nullptr) {
    dlclose(handle);
    return "unknown error";
  }
  const char* reason = dlerror();
  return reason != nullptr ? reason : "unknown error";
}

std::string pluginNameFromFile(const fs::path& file) {
  std::string stem = file.filename().string();
  if (stem.rfind(kPrefix, 0) == 0) stem = stem.substr(std::string(kPrefix).size());
  if (stem.size() > 3 && stem.ends_with(kSuffix)) stem.resize(stem.size() - 3);
  return stem;
}

}  // namespace

std::string abiMismatch(const AbiFingerprint& host, const AbiFingerprint& plugin) {
  std::string differences;
  auto note = [&differences](const std::string& what) {
    if (!differences.empty()) differences += "; ";
    differences += what;
  };
  if (host.framework_abi != plugin.framework_abi)
    note("framework ABI " + std::to_string(plugin.framework_abi) + " (host " + std::to_string(host.framework_abi) + ")");
  if (std::string(host.compiler) != plugin.compiler)
    note(std::string("compiler ") + plugin.compiler + " (host " + host.compiler + ")");
  if (host.cxx11_string_abi != plugin.cxx11_string_abi) note("libstdc++ string ABI differs");
  if (host.eigen_max_align_bytes != plugin.eigen_max_align_bytes ||
      host.eigen_max_static_align_bytes != plugin.eigen_max_static_align_bytes)
    note("Eigen alignment " + std::to_string(plugin.eigen_max_align_bytes) + " bytes (host " +
         std::to_string(host.eigen_max_align_bytes) + ")");
  return differences;
}

std::string describe(const AbiFingerprint& f) {
  return "framework ABI " + std::to_string(f.framework_abi) + ", " + f.compiler + ", Eigen alignment " +
         std::to_string(f.eigen_max_align_bytes) + "/" + std::to_string(f.eigen_max_static_align_bytes);
}

PluginLoader::PluginLoader(fs::path workflow_dir) : workflow_dir_(std::move(workflow_dir)) {
  if (!workflow_dir_.empty()) search_path_.push_back(workflow_dir_);
  for (auto& folder : environmentPluginPath()) search_path_.push_back(std::move(folder));
  search_path_.push_back(builtinPluginDir());
}

fs::path PluginLoader::builtinPluginDir() {
  const fs::path program = boost::dll::program_location().string();
  return (program.parent_path().parent_path() / "lib" / "bedload" / "plugins").lexically_normal();
}

std::string PluginLoader::fileNameFor(const std::string& plugin_name) { return kPrefix + plugin_name + kSuffix; }

fs::path PluginLoader::locate(const std::string& name_or_path) const {
  const bool is_path = name_or_path.find('/') != std::string::npos || name_or_path.ends_with(kSuffix);
  if (is_path) {
    fs::path file = name_or_path;
    if (file.is_relative() && !workflow_dir_.empty()) file = workflow_dir_ / file;
    if (pathExists(file)) return file;
    throw PluginError("plugin library '" + file.string() + "' does not exist");
  }
  const std::string file_name = fileNameFor(name_or_path);
  for (const auto& folder : search_path_) {
    const fs::path candidate = folder / file_name;
    if (pathExists(candidate)) return candidate;
  }
  throw PluginError("plugin '" + name_or_path + "' not found: no " + file_name + " in " + searchedText(search_path_) +
                    " (set BEDLOAD_PLUGIN_PATH or list the library's path)");
}

LoadedPlugin PluginLoader::load(const std::string& name_or_path, Registry& registry) {
  return loadFile(locate(name_or_path), registry);
}

LoadedPlugin PluginLoader::loadFile(const fs::path& file, Registry& registry) {
  const fs::path canonical = fs::weakly_canonical(file);
  for (const auto& plugin : registry.plugins())
    if (plugin.file == canonical) return plugin;

  auto library = std::make_shared<boost::dll::shared_library>();
  std::error_code error;
  library->load(canonical.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, error);
  if (error)
    throw PluginError("cannot load plugin library " + canonical.string() + ": " + dynamicLoaderError(canonical) +
                      " (searched " + searchedText(search_path_) + ")");
  if (!library->has("bedload_plugin_manifest"))
    throw PluginError(canonical.string() + " is not a bedload plugin: it exports no bedload_plugin_manifest");
  const auto entry = library->get_alias<const PluginManifest*()>("bedload_plugin_manifest");
  const PluginManifest* manifest = entry();
  if (manifest == nullptr || manifest->manifest_version != kManifestVersion)
    throw PluginError(canonical.string() + ": unsupported plugin manifest version");
  const std::string mismatch = abiMismatch(currentAbiFingerprint(), manifest->abi);
  if (!mismatch.empty())
    throw PluginError("plugin library " + canonical.string() + " was built for another framework: " + mismatch +
                      "; rebuild it against this bedload (" + describe(currentAbiFingerprint()) + ")");

  LoadedPlugin plugin{manifest->name, manifest->version, canonical};
  for (const auto& other : registry.plugins())
    if (other.name == plugin.name)
      throw PluginError("two libraries are named plugin '" + plugin.name + "': " + other.file.string() + " and " +
                        canonical.string());
  registry.setOrigin(canonical.string(), plugin.name, library);
  try {
    manifest->register_types(registry);
  } catch (const PluginError& e) {
    registry.setOrigin("built-in", "built-in", nullptr);
    throw PluginError(std::string(e.what()) + " (while loading " + canonical.string() + ")");
  }
  registry.setOrigin("built-in", "built-in", nullptr);
  registry.recordPlugin(plugin);
  return plugin;
}

std::vector<LoadedPlugin> PluginLoader::loadAll(Registry& registry) {
  std::vector<LoadedPlugin> plugins;
  std::set<std::string> seen;
  for (const auto& folder : search_path_) {
    if (!fs::is_directory(folder)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string file_name = entry.path().filename().string();
      if (file_name.rfind(kPrefix, 0) == 0 && file_name.ends_with(kSuffix)) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files)
      if (seen.insert(pluginNameFromFile(file)).second) plugins.push_back(loadFile(file, registry));
  }
  return plugins;
}

}  // namespace bedload
