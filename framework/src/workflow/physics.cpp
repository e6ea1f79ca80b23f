// The scene's physical constants: the workflow's `physics:` block, declared once.
//
// A component parameter declared with sceneConstant(NAME) mirrors the constant
// NAME. With a `physics:` block that states NAME, the component takes the value
// from it, and writing the parameter in the component (or with --set
// COMPONENT.PARAM) is refused, unless the component lists NAME under its own
// `own_physics: [...]` (a component that must differ says so). Without the
// block, the components that mirror a constant must agree on it (defaults
// included); `check` names both when they do not. `density_ratio` is derived,
// grain_density / fluid_density.
#include "physics.hpp"

#include <fmt/format.h>

namespace bedload::detail {

namespace {

constexpr const char* kDerivedRatio = "density_ratio";

void readQuantity(LoaderContext& context, const ParamSpec& spec, const YAML::Node& written, const YAML::Node& value,
                  const std::string& origin) {
  const std::string path = joinPath("physics", spec.name);
  std::string error;
  const auto converted = convertValue(spec, value, error);
  if (!converted) return context.error(written, path, error + origin);
  if (const std::string violation = spec.rangeViolationWithUnit(*converted); !violation.empty())
    return context.error(written, path, violation + origin);
  context.workflow().physics[spec.name] = {std::get<double>(*converted), context.at(written)};
}

ParamSpec constantSpec(const char* name, const char* unit, bool zero_allowed, const char* doc) {
  ParamSpec spec;
  spec.name = name;
  spec.unit = unit;
  spec.doc = doc;
  spec.min = 0.0;
  spec.min_exclusive = !zero_allowed;
  return spec;
}

}  // namespace


void readPhysics(LoaderContext& context, const YAML::Node& root) {
  auto overrides = context.component_overrides.extract("physics");  // --set physics.NAME=VALUE
  const YAML::Node physics = root["physics"];
  if (physics && !physics.IsMap())
    return context.error(physics, "physics", "expected a mapping of scene constants, e.g. {gravity: 9.81, slope: 0.1}");
  std::vector<std::string> names;
  for (const auto& spec : sceneConstants()) names.push_back(spec.name);
  if (physics) context.checkKeys(physics, "physics", names, {});
  if (!overrides.empty())
    for (const auto& [key, value] : overrides.mapped())
      if (std::find(names.begin(), names.end(), key) == names.end())
        context.diagnostics().add({"<command line>", 1, 1}, "--set physics." + key,
                                  "unknown scene constant '" + key + "'" + didYouMean(key, names) +
                                      "; scene constants: " + joinNames(names));
  for (const auto& spec : sceneConstants()) {
    const YAML::Node written = physics ? physics[spec.name] : YAML::Node(YAML::NodeType::Undefined);
    if (!overrides.empty() && overrides.mapped().count(spec.name)) {
      readQuantity(context, spec, written ? written : root, overrides.mapped().at(spec.name),
                   " (set on the command line)");
    } else if (written) {
      const ResolvedNode resolved = context.substitute(written, joinPath("physics", spec.name));
      if (resolved.node.IsDefined()) readQuantity(context, spec, written, resolved.node, resolved.origin);
    }
  }
}

std::optional<double> physicsValue(const Workflow& workflow, const std::string& name) {
  const auto& physics = workflow.physics;
  if (name == kDerivedRatio) {
    const auto grain = physics.find("grain_density"), fluid = physics.find("fluid_density");
    if (grain == physics.end() || fluid == physics.end() || fluid->second.value <= 0.0) return std::nullopt;
    return grain->second.value / fluid->second.value;
  }
  const auto found = physics.find(name);
  return found == physics.end() ? std::nullopt : std::optional<double>(found->second.value);
}

std::string physicsOrigin(const Workflow& workflow, const std::string& name) {
  const auto location = [&](const std::string& key) {
    const SourceLocation& where = workflow.physics.at(key).where;
    return fmt::format("physics.{} at {}:{}:{}", key, where.file, where.line, where.column);
  };
  if (name == kDerivedRatio) return location("grain_density") + " over " + location("fluid_density");
  return location(name);
}

void checkSceneAgreement(LoaderContext& context, const std::vector<SceneConstantUse>& uses) {
  for (std::size_t a = 0; a < uses.size(); ++a)
    for (std::size_t b = 0; b < a; ++b) {
      if (uses[a].constant != uses[b].constant || uses[a].value == uses[b].value) continue;
      context.diagnostics().add(uses[a].where, uses[a].path,
                                fmt::format("= {} ({}), but {} = {} ({}): the components disagree on the scene "
                                            "constant {}; declare it once in `physics: {{{}: ...}}`",
                                            uses[a].value, uses[a].origin, uses[b].path, uses[b].value,
                                            uses[b].origin, uses[a].constant, uses[a].constant));
      break;
    }
}

}  // namespace bedload::detail

namespace bedload {

const std::vector<ParamSpec>& sceneConstants() {
  static const std::vector<ParamSpec> constants = {
      detail::constantSpec("gravity", "m/s^2", true, "magnitude of gravity |g|"),
      detail::constantSpec("slope", "1", true, "bed slope tan(a); gravity is |g| (sin a, 0, -cos a)"),
      detail::constantSpec("grain_density", "kg/m^3", false, "grain density rho_p"),
      detail::constantSpec("fluid_density", "kg/m^3", true, "fluid density rho_f (0: a dry scene)"),
      detail::constantSpec("fluid_viscosity", "m^2/s", false, "fluid kinematic viscosity nu_f"),
  };
  return constants;
}

}  // namespace bedload
