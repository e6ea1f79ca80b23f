// Internal to the workflow loader: the state shared by its passes.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>

#include "bedload/workflow/workflow.hpp"
#include "bedload/workflow/yaml_values.hpp"

namespace bedload::detail {

// A value after `${name}` substitution, with where it came from for messages.
struct ResolvedNode {
  YAML::Node node;
  std::string origin;  // empty, or " (from parameter 'theta' = ...)"
};

class LoaderContext {
 public:
  LoaderContext(std::filesystem::path file, Registry& registry) : file_(std::move(file)), registry_(registry) {}

  const std::string& fileName() const { return file_name_; }
  void setFileName(std::string name) { file_name_ = std::move(name); }
  const std::filesystem::path& file() const { return file_; }
  Registry& registry() { return registry_; }
  Diagnostics& diagnostics() { return diagnostics_; }
  Workflow& workflow() { return workflow_; }

  SourceLocation at(const YAML::Node& node) const { return locationOf(node, file_name_); }
  void error(const YAML::Node& node, const std::string& path, const std::string& message) {
    diagnostics_.add(at(node), path, message);
  }
  // Reports keys of `map` not in `allowed` (with "did you mean") and missing `required` keys.
  void checkKeys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed,
                 const std::vector<std::string>& required);
  // `${name}` references to workflow parameters, replaced by their values, and
  // `${expression}` arithmetic on numeric ones (see expression.hpp).
  ResolvedNode substitute(const YAML::Node& node, const std::string& path);
  // The same for `text`, a part of the scalar `where` (problems are reported at `where`).
  ResolvedNode substituteText(const YAML::Node& where, const std::string& text, const std::string& path);

  // Component parameter overrides from --set COMPONENT.PARAM=VALUE, by component.
  std::map<std::string, std::map<std::string, YAML::Node>> component_overrides;

 private:
  const WorkflowParameter* findParameter(const std::string& name) const;
  std::string unknownParameterMessage(const std::string& name) const;
  ResolvedNode evaluate(const YAML::Node& node, const std::string& text, const std::string& path);

  std::filesystem::path file_;
  std::string file_name_;
  Registry& registry_;
  Diagnostics diagnostics_;
  Workflow workflow_;
};

std::string joinPath(const std::string& parent, const std::string& key);
std::string indexPath(const std::string& parent, std::size_t index);

void readParameters(LoaderContext& context, const YAML::Node& root, const std::vector<Override>& overrides);
void loadPlugins(LoaderContext& context, const YAML::Node& root);
void readComponents(LoaderContext& context, const YAML::Node& root);
void readGraph(LoaderContext& context, const YAML::Node& root);
void readSchedule(LoaderContext& context, const YAML::Node& root);
void readRunSettings(LoaderContext& context, const YAML::Node& root);
// After validation: builds the components, connects ports, resolves the time step.
void constructComponents(LoaderContext& context, const YAML::Node& root);

}  // namespace bedload::detail
