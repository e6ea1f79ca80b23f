// The type registry: every component type, built-in or from a plugin library,
// is registered through the same Registrar with its kind, declared parameters,
// ports and factory.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"
#include "bedload/core/params.hpp"

namespace bedload {

using ComponentFactory = std::unique_ptr<Component> (*)(const ParamSet&);

struct BEDLOAD_API TypeInfo {
  // Keeps the plugin library mapped while the type (and its factory code) lives.
  // Declared first so that it is released last.
  std::shared_ptr<void> library;
  Kind kind = Kind::Stage;
  std::string name;
  ParamDecl params;
  Ports ports;  // empty for closures
  ComponentFactory factory = nullptr;
  std::string origin;  // library file, or "built-in"
  std::string plugin;  // plugin name, or "built-in"
};

// A plugin library whose types are in the registry.
struct BEDLOAD_API LoadedPlugin {
  std::string name;
  std::string version;
  std::filesystem::path file;
};

class BEDLOAD_API Registrar {
 public:
  virtual ~Registrar();
  virtual void add(TypeInfo info) = 0;
};

class BEDLOAD_API Registry : public Registrar {
 public:
  // Throws PluginError on a duplicate (kind, name).
  void add(TypeInfo info) override;
  const TypeInfo* find(Kind kind, const std::string& name) const;
  std::vector<std::string> typeNames(Kind kind) const;
  std::vector<const TypeInfo*> all() const;
  // Origin and plugin stamped on types added from now on (set by the loader).
  void setOrigin(std::string origin, std::string plugin, std::shared_ptr<void> library);
  void recordPlugin(LoadedPlugin plugin) { plugins_.push_back(std::move(plugin)); }
  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

 private:
  std::map<std::pair<Kind, std::string>, TypeInfo> types_;
  std::string origin_ = "built-in";
  std::string plugin_ = "built-in";
  std::shared_ptr<void> library_;
  std::vector<LoadedPlugin> plugins_;
};

// Registers a component class T that provides:
//   static constexpr Kind kind; static constexpr const char* type_name;
//   static ParamDecl validParams(); and, for nodes, static Ports ports();
//   a constructor T(const ParamSet&).
template <class T>
void registerType(Registrar& registrar) {
  TypeInfo info;
  info.kind = T::kind;
  info.name = T::type_name;
  info.params = T::validParams();
  if constexpr (requires { T::ports(); }) info.ports = T::ports();
  info.factory = [](const ParamSet& params) -> std::unique_ptr<Component> { return std::make_unique<T>(params); };
  registrar.add(std::move(info));
}

// The framework's own types (writers and other generic nodes).
BEDLOAD_API void registerBuiltinTypes(Registrar& registrar);

}  // namespace bedload
