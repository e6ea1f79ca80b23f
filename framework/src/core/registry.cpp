#include "bedload/core/registry.hpp"

#include "bedload/core/diagnostics.hpp"

namespace bedload {

Registrar::~Registrar() = default;

void Registry::add(TypeInfo info) {
  const auto key = std::make_pair(info.kind, info.name);
  if (const auto it = types_.find(key); it != types_.end())
    throw PluginError("duplicate " + toString(info.kind) + " type '" + info.name + "': registered by " +
                      it->second.origin + " and again by " + origin_);
  if (info.factory == nullptr) throw PluginError("type '" + info.name + "' registered without a factory");
  info.origin = origin_;
  info.plugin = plugin_;
  info.library = library_;
  types_.emplace(key, std::move(info));
}

const TypeInfo* Registry::find(Kind kind, const std::string& name) const {
  const auto it = types_.find({kind, name});
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::typeNames(Kind kind) const {
  std::vector<std::string> names;
  for (const auto& [key, info] : types_)
    if (key.first == kind) names.push_back(key.second);
  return names;
}

std::vector<const TypeInfo*> Registry::all() const {
  std::vector<const TypeInfo*> result;
  for (const auto& [key, info] : types_) result.push_back(&info);
  return result;
}

void Registry::setOrigin(std::string origin, std::string plugin, std::shared_ptr<void> library) {
  origin_ = std::move(origin);
  plugin_ = std::move(plugin);
  library_ = std::move(library);
}

}  // namespace bedload
