// Workflow parameters, --set overrides and plugin libraries.
#include "loader_context.hpp"

namespace bedload::detail {

namespace {

const std::vector<std::string> kParameterKeys = {"default", "unit", "doc"};

// "number", "bool", "list" or "string": the kind of value a parameter holds.
std::string valueKind(const YAML::Node& node) {
  if (node.IsSequence()) return "list";
  if (node.IsMap()) return "mapping";
  if (scalarAsBool(node)) return "bool";
  if (scalarAsDouble(node)) return "number";
  return "string";
}

std::optional<YAML::Node> parseOverrideValue(LoaderContext& context, const Override& override_) {
  try {
    return YAML::Load(override_.value);
  } catch (const YAML::Exception& e) {
    context.diagnostics().add({"<command line>", 1, 1}, "--set " + override_.key,
                              "cannot parse value '" + override_.value + "': " + e.msg);
    return std::nullopt;
  }
}

void applyParameterOverride(LoaderContext& context, const Override& override_, const YAML::Node& value) {
  auto& parameters = context.workflow().parameters;
  for (auto& parameter : parameters) {
    if (parameter.name != override_.key) continue;
    const std::string expected = valueKind(parameter.value);
    const std::string got = valueKind(value);
    if (expected != got && expected != "string") {
      context.diagnostics().add({"<command line>", 1, 1}, "--set " + override_.key,
                                "expected a " + expected + " like the default " + describeNode(parameter.value) +
                                    ", got " + describeNode(value));
      return;
    }
    parameter.value = value;
    parameter.overridden = true;
    return;
  }
  const auto names = context.workflow().parameterNames();
  context.diagnostics().add({"<command line>", 1, 1}, "--set " + override_.key,
                            "unknown workflow parameter '" + override_.key + "'" +
                                didYouMean(override_.key, names) +
                                "; declared parameters: " + joinNames(names) +
                                " (or use COMPONENT.PARAM=VALUE for a component parameter)");
}

}  // namespace

void readParameters(LoaderContext& context, const YAML::Node& root, const std::vector<Override>& overrides) {
  const YAML::Node parameters = root["parameters"];
  if (parameters && !parameters.IsMap()) {
    context.error(parameters, "parameters", "expected a mapping of parameter names to {default, unit, doc}");
  } else if (parameters) {
    for (const auto& item : parameters) {
      const std::string name = item.first.Scalar();
      const std::string path = joinPath("parameters", name);
      if (!item.second.IsMap()) {
        context.error(item.second, path, "expected {default: VALUE, unit: UNIT, doc: TEXT}");
        continue;
      }
      context.checkKeys(item.second, path, kParameterKeys, {"default"});
      if (!item.second["default"]) continue;
      WorkflowParameter parameter;
      parameter.name = name;
      parameter.value = item.second["default"];
      parameter.where = context.at(item.first);
      if (item.second["unit"]) parameter.unit = item.second["unit"].Scalar();
      if (item.second["doc"]) parameter.doc = item.second["doc"].Scalar();
      context.workflow().parameters.push_back(std::move(parameter));
    }
  }
  for (const auto& override_ : overrides) {
    const auto value = parseOverrideValue(context, override_);
    if (!value) continue;
    const auto dot = override_.key.find('.');
    if (dot == std::string::npos) applyParameterOverride(context, override_, *value);
    else context.component_overrides[override_.key.substr(0, dot)][override_.key.substr(dot + 1)] = *value;
  }
}

void loadPlugins(LoaderContext& context, const YAML::Node& root) {
  const YAML::Node plugins = root["plugins"];
  if (!plugins) return;
  if (!plugins.IsSequence()) {
    context.error(plugins, "plugins", "expected a list of plugin names or library paths");
    return;
  }
  PluginLoader loader(context.file().parent_path());
  for (std::size_t i = 0; i < plugins.size(); ++i) {
    const YAML::Node item = plugins[i];
    if (!item.IsScalar()) {
      context.error(item, indexPath("plugins", i), "expected a plugin name, got " + describeNode(item));
      continue;
    }
    try {
      context.workflow().plugins.push_back(loader.load(item.Scalar(), context.registry()));
    } catch (const PluginError& e) {
      context.error(item, indexPath("plugins", i), e.what());
    }
  }
}

}  // namespace bedload::detail
