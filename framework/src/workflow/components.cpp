// Components: kind, type and validated parameters; construction and wiring.
#include <set>

#include <fmt/format.h>

#include "loader_context.hpp"
#include "physics.hpp"

namespace bedload::detail {

namespace {

const std::vector<std::string> kComponentKeys = {"kind", "type", "params", "own_physics"};

std::string unknownTypeMessage(LoaderContext& context, Kind kind, const std::string& type) {
  const auto names = context.registry().typeNames(kind);
  std::string message = "unknown " + toString(kind) + " type '" + type + "'" + didYouMean(type, names) +
                        "; registered " + toString(kind) + " types: " + joinNames(names);
  for (const auto* info : context.registry().all())
    if (info->name == type) message += " ('" + type + "' is a " + toString(info->kind) + ")";
  return message + "; is the plugin that provides it listed under plugins:? (`bedload plugins` lists all)";
}

// Reads name, kind and type of every component; parameters come in a second pass.
void readComponentHeaders(LoaderContext& context, const YAML::Node& components) {
  for (const auto& item : components) {
    const std::string name = item.first.Scalar();
    const std::string path = joinPath("components", name);
    const YAML::Node body = item.second;
    if (!body.IsMap()) {
      context.error(body, path, "expected {kind: KIND, type: TYPE, params: {...}}");
      continue;
    }
    context.checkKeys(body, path, kComponentKeys, {"kind", "type"});
    if (!body["kind"] || !body["type"]) continue;
    const std::string kind_text = body["kind"].Scalar();
    const auto kind = kindFromString(kind_text);
    if (!kind) {
      context.error(body["kind"], path + ".kind",
                    "unknown kind '" + kind_text + "'" +
                        didYouMean(kind_text, kindNames()) +
                        "; valid kinds: " + joinNames(kindNames()));
      continue;
    }
    const TypeInfo* type = context.registry().find(*kind, body["type"].Scalar());
    if (type == nullptr) {
      context.error(body["type"], path + ".type", unknownTypeMessage(context, *kind, body["type"].Scalar()));
      continue;
    }
    ComponentInstance instance;
    instance.name = name;
    instance.kind = *kind;
    instance.type = type;
    instance.where = context.at(item.first);
    context.workflow().components.push_back(std::move(instance));
  }
}

class ParamValidator {
 public:
  ParamValidator(LoaderContext& context, ComponentInstance& instance, const YAML::Node& body,
                 std::vector<SceneConstantUse>& scene_uses)
      : context_(context), instance_(instance), body_(body), path_(joinPath("components", instance.name)),
        scene_uses_(scene_uses) {}

  void run() {
    const YAML::Node params = body_["params"];
    if (params && !params.IsMap()) {
      context_.error(params, path_ + ".params", "expected a mapping of parameter names to values");
      return;
    }
    const ParamDecl& decl = instance_.type->params;
    if (params) reportUnknownKeys(params, decl);
    const auto& overrides = context_.component_overrides[instance_.name];
    for (const auto& [key, value] : overrides)
      if (decl.find(key) == nullptr) reportUnknownOverride(key, decl);
    readOwnPhysics(decl);
    bool all_valid = true;
    for (const auto& spec : decl.specs()) {
      const auto override_it = overrides.find(spec.name);
      const bool is_written = params && params[spec.name];
      const bool is_scene_constant = !spec.scene_constant.empty() && !own_physics_.count(spec.scene_constant);
      if (is_scene_constant && physicsValue(context_.workflow(), spec.scene_constant)) {
        all_valid &= takeFromPhysics(spec, override_it != overrides.end(), is_written ? params[spec.name] : body_);
        continue;
      }
      if (override_it != overrides.end())
        all_valid &= validate(spec, override_it->second, is_written ? params[spec.name] : body_,
                              " (set on the command line)");
      else if (is_written)
        all_valid &= validateWritten(spec, params[spec.name]);
      else if (spec.default_value)
        instance_.params.set(spec.name, *spec.default_value);
      else if (spec.required())
        all_valid &= reportMissing(spec);
      if (is_scene_constant && instance_.params.has(spec.name))
        recordSceneUse(spec, override_it != overrides.end(), is_written ? params[spec.name] : body_, is_written);
    }
    if (all_valid) runCrossChecks(decl, params);
  }

 private:
  std::string paramPath(const std::string& name) const { return path_ + ".params." + name; }

  // `own_physics: [NAME, ...]`: scene constants this component sets for itself.
  void readOwnPhysics(const ParamDecl& decl) {
    const YAML::Node own = body_["own_physics"];
    if (!own) return;
    std::vector<std::string> mirrored;
    for (const auto& spec : decl.specs())
      if (!spec.scene_constant.empty()) mirrored.push_back(spec.scene_constant);
    if (!own.IsSequence()) {
      context_.error(own, path_ + ".own_physics", "expected a list of scene constants, e.g. [slope]");
      return;
    }
    for (const auto& item : own) {
      const std::string name = item.IsScalar() ? item.Scalar() : describeNode(item);
      if (std::find(mirrored.begin(), mirrored.end(), name) != mirrored.end()) own_physics_.insert(name);
      else
        context_.error(item, path_ + ".own_physics",
                       "'" + name + "' is not a scene constant of " + instance_.type->name + didYouMean(name, mirrored) +
                           "; its scene constants: " + joinNames(mirrored));
    }
  }

  // The value of the `physics:` block; a copy in the component is refused.
  bool takeFromPhysics(const ParamSpec& spec, bool overridden, const YAML::Node& where) {
    const std::string& constant = spec.scene_constant;
    const std::string origin = physicsOrigin(context_.workflow(), constant);
    if (overridden || where != body_) {
      context_.error(where, paramPath(spec.name),
                     "'" + spec.name + "' is the scene constant " + constant + ", declared once in " + origin +
                         (overridden ? "; set it with --set physics." + constant : "; remove it here") +
                         ", or list it under this component's `own_physics: [" + constant + "]` if it must differ");
      return false;
    }
    return store(spec, *physicsValue(context_.workflow(), constant), body_, " (from " + origin + ")");
  }

  void recordSceneUse(const ParamSpec& spec, bool overridden, const YAML::Node& where, bool written) {
    const auto* value = std::get_if<double>(&instance_.params.values().at(spec.name));
    if (value == nullptr) return;
    const SourceLocation location = context_.at(where);
    const std::string origin = overridden ? "set on the command line"
                               : written  ? fmt::format("written at line {}", location.line)
                                          : "the default";
    scene_uses_.push_back({spec.scene_constant, paramPath(spec.name), origin, *value, location});
  }

  void reportUnknownKeys(const YAML::Node& params, const ParamDecl& decl) {
    for (const auto& item : params) {
      const std::string key = item.first.Scalar();
      if (decl.find(key) != nullptr) continue;
      context_.error(item.first, paramPath(key),
                     decl.unknownKeyMessage(key, toString(instance_.kind) + " type '" + instance_.type->name + "'"));
    }
  }

  void reportUnknownOverride(const std::string& key, const ParamDecl& decl) {
    context_.diagnostics().add({"<command line>", 1, 1}, "--set " + instance_.name + "." + key,
                               decl.unknownKeyMessage(key, instance_.type->name));
  }

  bool validateWritten(const ParamSpec& spec, const YAML::Node& written) {
    const ResolvedNode resolved = context_.substitute(written, paramPath(spec.name));
    if (!resolved.node.IsDefined()) return false;
    return validate(spec, resolved.node, written, resolved.origin);
  }

  // Converts and range-checks `value`; problems are reported at `where`.
  bool validate(const ParamSpec& spec, const YAML::Node& value, const YAML::Node& where, const std::string& origin) {
    std::string error;
    const auto converted = convertValue(spec, value, error);
    if (!converted) {
      context_.error(where, paramPath(spec.name), error + origin);
      return false;
    }
    return store(spec, *converted, where, origin);
  }

  // Range-checks a typed `value` and keeps it; a violation is reported at `where`.
  bool store(const ParamSpec& spec, const ParamValue& value, const YAML::Node& where, const std::string& origin) {
    if (const std::string violation = spec.rangeViolationWithUnit(value); !violation.empty()) {
      context_.error(where, paramPath(spec.name), violation + origin);
      return false;
    }
    instance_.params.set(spec.name, value);
    return true;
  }

  bool reportMissing(const ParamSpec& spec) {
    context_.error(body_["params"] ? body_["params"] : body_, path_ + ".params",
                   "missing required parameter '" + spec.name + "' (" + toString(spec.type) +
                       (spec.unit.empty() ? "" : ", " + spec.unit) + "): " + spec.doc);
    return false;
  }

  void runCrossChecks(const ParamDecl& decl, const YAML::Node& params) {
    std::vector<ParamIssue> issues;
    for (const auto check : decl.crossChecks()) check(instance_.params, issues);
    for (const auto& issue : issues) {
      const YAML::Node where = params && params[issue.param] ? params[issue.param] : body_;
      context_.error(where, paramPath(issue.param), issue.message);
    }
  }

  LoaderContext& context_;
  ComponentInstance& instance_;
  const YAML::Node body_;
  const std::string path_;
  std::vector<SceneConstantUse>& scene_uses_;
  std::set<std::string> own_physics_;
};

void checkReferences(LoaderContext& context, const YAML::Node& components) {
  auto& workflow = context.workflow();
  for (auto& instance : workflow.components) {
    for (const auto& spec : instance.type->params.specs()) {
      if (spec.type != ParamType::Reference || !instance.params.has(spec.name)) continue;
      const std::string& target = instance.params.getString(spec.name);
      const ComponentInstance* referenced = workflow.find(target);
      const YAML::Node body = components[instance.name];
      const YAML::Node where = body["params"] && body["params"][spec.name] ? body["params"][spec.name] : body;
      const std::string path = "components." + instance.name + ".params." + spec.name;
      if (referenced == nullptr) {
        context.error(where, path,
                      "no component named '" + target + "'; components of kind " + toString(*spec.reference_kind) +
                          ": " + joinNames(workflow.componentNames(*spec.reference_kind)));
      } else if (referenced->kind != *spec.reference_kind) {
        context.error(where, path,
                      "'" + target + "' is a " + toString(referenced->kind) + ", expected a " +
                          toString(*spec.reference_kind));
      }
    }
  }
}

}  // namespace

void readComponents(LoaderContext& context, const YAML::Node& root) {
  const YAML::Node components = root["components"];
  if (!components) return;
  if (!components.IsMap()) {
    context.error(components, "components", "expected a mapping of component names to {kind, type, params}");
    return;
  }
  readComponentHeaders(context, components);
  for (const auto& [name, overrides] : context.component_overrides)
    if (context.workflow().find(name) == nullptr && !components[name])
      context.diagnostics().add({"<command line>", 1, 1}, "--set " + name + "." + overrides.begin()->first,
                                "no component named '" + name + "'");
  std::vector<SceneConstantUse> scene_uses;
  for (auto& instance : context.workflow().components)
    ParamValidator(context, instance, components[instance.name], scene_uses).run();
  checkSceneAgreement(context, scene_uses);
  checkReferences(context, components);
}

}  // namespace bedload::detail
