#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "expression.hpp"
#include "loader_context.hpp"
#include "physics.hpp"

namespace bedload {

namespace detail {

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string indexPath(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

void LoaderContext::checkKeys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed,
                              const std::vector<std::string>& required) {
  for (const auto& item : map) {
    const std::string key = item.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    error(item.first, joinPath(path, key),
          "unknown key '" + key + "'" + didYouMean(key, allowed) +
              "; valid keys: " + joinNames(allowed));
  }
  for (const auto& key : required)
    if (!map[key]) error(map, path.empty() ? key : path, "missing required key '" + key + "'");
}

const WorkflowParameter* LoaderContext::findParameter(const std::string& name) const {
  for (const auto& parameter : workflow_.parameters)
    if (parameter.name == name) return &parameter;
  return nullptr;
}

std::string LoaderContext::unknownParameterMessage(const std::string& name) const {
  const auto names = workflow_.parameterNames();
  return "unknown workflow parameter '" + name + "'" + didYouMean(name, names) + "; declared parameters: " +
         joinNames(names);
}

ResolvedNode LoaderContext::substitute(const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) return {node, ""};
  return substituteText(node, node.Scalar(), path);
}

ResolvedNode LoaderContext::substituteText(const YAML::Node& where, const std::string& text, const std::string& path) {
  static const std::regex whole(R"(^\$\{([A-Za-z_][A-Za-z0-9_]*)\}$)");
  static const std::regex expression(R"(^\$\{(.*)\}$)");
  std::smatch match;
  if (std::regex_match(text, match, whole)) {
    const std::string name = match[1];
    if (const auto* parameter = findParameter(name)) {
      const std::string value_text = parameter->value.IsScalar() ? parameter->value.Scalar() : describeNode(parameter->value);
      return {parameter->value, " (from parameter '" + name + "' = " + value_text +
                                    (parameter->overridden ? ", set on the command line)" : ")")};
    }
    error(where, path, unknownParameterMessage(name));
    return {YAML::Node(YAML::NodeType::Undefined), ""};
  }
  if (!std::regex_match(text, match, expression)) return {text == where.Scalar() ? where : YAML::Node(text), ""};
  return evaluate(where, match[1], path);
}

// `${expression}`: arithmetic on numeric workflow parameters.
ResolvedNode LoaderContext::evaluate(const YAML::Node& node, const std::string& text, const std::string& path) {
  const NameLookup lookup = [this](const std::string& name, std::string& message) -> std::optional<double> {
    const auto* parameter = findParameter(name);
    if (!parameter) {
      message = unknownParameterMessage(name);
      return std::nullopt;
    }
    const auto value = scalarAsDouble(parameter->value);
    if (!value) message = "parameter '" + name + "' = " + describeNode(parameter->value) + " is not a number";
    return value;
  };
  std::string message;
  const auto value = evaluateExpression(text, lookup, message);
  if (!value) {
    error(node, path, "in ${" + text + "}: " + message);
    return {YAML::Node(YAML::NodeType::Undefined), ""};
  }
  return {YAML::Node(fmt::format("{:.17g}", *value)), " (from ${" + text + "} = " + fmt::format("{:.6g}", *value) + ")"};
}

namespace {

const std::vector<std::string> kTopLevelKeys = {"format",     "name",  "description", "parameters", "physics",
                                                "plugins",    "components", "graph", "schedule",   "run", "extends"};

constexpr std::uintmax_t kLargestWorkflowBytes = 1u << 20;

// Parses the file context.fileName() names; problems are reported there.
std::optional<YAML::Node> parseDocument(LoaderContext& context) {
  std::error_code error;
  const bool regular = std::filesystem::is_regular_file(context.fileName(), error);
  if (!regular || std::filesystem::file_size(context.fileName(), error) > kLargestWorkflowBytes) {
    context.diagnostics().add({context.fileName(), 0, 0}, "",
                              regular ? "the workflow file is larger than 1 MB: not a workflow"
                                      : "cannot read the workflow file: not a regular file");
    return std::nullopt;
  }
  std::ifstream in(context.fileName());
  if (!in) {
    context.diagnostics().add({context.fileName(), 0, 0}, "", "cannot read the workflow file");
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    YAML::Node document = YAML::Load(text.str());
    reportDuplicateKeys(document, context.fileName(), context.diagnostics());
    return document;
  } catch (const YAML::ParserException& e) {
    context.diagnostics().add({context.fileName(), e.mark.line + 1, e.mark.column + 1}, "",
                              "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
}

const std::vector<std::string> kDerivedKeys = {"format", "extends", "name", "description", "parameters"};

constexpr int kMaxExtendsDepth = 8;

// `extends: BASE.yaml` (relative to the derived file): the base workflow with
// other defaults of its parameters, and its own name and description. The rest
// is read from the base, and problems there are reported in the base file. A
// base may extend another (campaign cases extend the campaign's workflow),
// up to kMaxExtendsDepth levels.
std::optional<YAML::Node> extendBase(LoaderContext& context, const YAML::Node& derived,
                                     const std::filesystem::path& derived_file, int depth = 1) {
  context.checkKeys(derived, "", kDerivedKeys, {"format", "extends"});
  const YAML::Node extends = derived["extends"];
  if (!extends.IsScalar()) {
    context.error(extends, "extends", "expected the file name of the base workflow, got " + describeNode(extends));
    return std::nullopt;
  }
  const std::string derived_name = context.fileName();
  const auto base_file = derived_file.parent_path() / extends.Scalar();
  if (std::error_code error; !std::filesystem::is_regular_file(base_file, error)) {
    context.error(extends, "extends", "the base workflow " + base_file.string() + " is not a readable file");
    return std::nullopt;
  }
  context.setFileName(base_file.string());
  auto base = parseDocument(context);
  if (base && !base->IsMap()) {
    context.error(*base, "", "a base workflow must be a mapping");
    base.reset();
  }
  if (base && (*base)["extends"]) {
    if (depth < kMaxExtendsDepth) {
      base = extendBase(context, *base, base_file, depth + 1);
    } else {
      context.error((*base)["extends"], "extends",
                    fmt::format("more than {} levels of `extends` (does a workflow extend itself?)", kMaxExtendsDepth));
      base.reset();
    }
  }
  if (!base) return std::nullopt;
  const YAML::Node parameters = derived["parameters"];
  if (parameters && parameters.IsMap()) {
    for (const auto& item : parameters) {
      const std::string name = item.first.Scalar();
      if ((*base)["parameters"][name]) {
        (*base)["parameters"][name] = item.second;
        continue;
      }
      std::vector<std::string> names;
      for (const auto& declared : (*base)["parameters"]) names.push_back(declared.first.Scalar());
      context.diagnostics().add(locationOf(item.first, derived_name), joinPath("parameters", name),
                                "the base workflow declares no parameter '" + name + "'" + didYouMean(name, names) +
                                    "; its parameters: " + joinNames(names));
    }
  } else if (parameters) {
    context.diagnostics().add(locationOf(parameters, derived_name), "parameters",
                              "expected a mapping of the base's parameter names to {default, unit, doc}");
  }
  for (const char* key : {"name", "description"}) {
    if (derived[key]) (*base)[key] = derived[key];
    else base->remove(key);
  }
  return base;
}

void readEnvelope(LoaderContext& context, const YAML::Node& root) {
  context.checkKeys(root, "", kTopLevelKeys, {"format", "components", "schedule", "run"});
  if (const auto format = root["format"]; format && (!format.IsScalar() || format.Scalar() != kWorkflowFormat))
    context.error(format, "format", "unsupported format " + describeNode(format) + "; expected " + kWorkflowFormat);
  Workflow& workflow = context.workflow();
  workflow.name = context.file().stem().string();
  if (const auto name = root["name"]) {
    if (name.IsScalar()) workflow.name = name.Scalar();
    else context.error(name, "name", "expected a string, got " + describeNode(name));
  }
  if (const auto description = root["description"]; description && description.IsScalar())
    workflow.description = description.Scalar();
}

}  // namespace
}  // namespace detail

std::vector<Override> parseOverrides(const std::vector<std::string>& arguments, Diagnostics& diagnostics) {
  static const std::regex form(R"(^([A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)?)=(.*)$)");
  std::vector<Override> overrides;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    std::smatch match;
    if (!std::regex_match(arguments[i], match, form) || match[3].length() == 0) {
      diagnostics.add({"<command line>", 1, static_cast<int>(i + 1)}, "--set " + arguments[i],
                      "expected NAME=VALUE or COMPONENT.PARAM=VALUE");
      continue;
    }
    overrides.push_back({match[1], match[3]});
  }
  return overrides;
}

const ComponentInstance* Workflow::find(const std::string& component) const {
  for (const auto& instance : components)
    if (instance.name == component) return &instance;
  return nullptr;
}

std::vector<std::string> Workflow::parameterNames() const {
  std::vector<std::string> names;
  for (const auto& parameter : parameters) names.push_back(parameter.name);
  return names;
}

std::vector<std::string> Workflow::componentNames(std::optional<Kind> kind) const {
  std::vector<std::string> names;
  for (const auto& instance : components)
    if (!kind || instance.kind == *kind) names.push_back(instance.name);
  return names;
}

std::vector<std::string> Workflow::nodesInGraphOrder() const {
  std::vector<std::string> order;
  for (const auto when : {ScheduleEntry::When::Start, ScheduleEntry::When::Every, ScheduleEntry::When::End})
    for (const auto& entry : schedule)
      if (entry.when == when) order.insert(order.end(), entry.run.begin(), entry.run.end());
  return order;
}

Workflow loadWorkflow(const std::filesystem::path& file, const std::vector<Override>& overrides, Registry& registry) {
  detail::LoaderContext context(file, registry);
  context.setFileName(file.string());
  auto root = detail::parseDocument(context);
  if (root && !root->IsMap()) {
    context.error(*root, "", "a workflow must be a mapping with keys " + joinNames(detail::kTopLevelKeys));
    root.reset();
  }
  if (root && (*root)["extends"]) root = detail::extendBase(context, *root, file);
  if (!root) throw InputError(context.diagnostics().items());
  context.diagnostics().throwIfAny();

  context.workflow().file = file;
  try {
    detail::readEnvelope(context, *root);
    detail::readParameters(context, *root, overrides);
    detail::loadPlugins(context, *root);
    detail::readPhysics(context, *root);
    detail::readComponents(context, *root);
    detail::readGraph(context, *root);
    detail::readSchedule(context, *root);
    detail::readRunSettings(context, *root);
  } catch (const YAML::Exception& e) {
    // A structure the passes above did not expect (e.g. a list where a key was due).
    context.diagnostics().add({context.fileName(), e.mark.line + 1, e.mark.column + 1}, "",
                              "unexpected structure: " + e.msg);
  }
  context.diagnostics().throwIfAny();
  detail::constructComponents(context, *root);
  context.diagnostics().throwIfAny();
  return std::move(context.workflow());
}

}  // namespace bedload
