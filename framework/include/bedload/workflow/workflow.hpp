// A workflow: the YAML file that declares an experiment -- named parameters,
// the scene's physical constants (`physics:`), plugin libraries, components (kind, type, params), a graph of edges between
// typed ports, a schedule with sub-cycling, and the run settings. Loading
// validates everything and reports all problems together as
// `FILE:LINE:COL: key.path: message`; nothing runs unless the file is valid.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bedload/core/component.hpp"
#include "bedload/core/diagnostics.hpp"
#include "bedload/core/export.hpp"
#include "bedload/core/params.hpp"
#include "bedload/core/plugin_loader.hpp"
#include "bedload/core/registry.hpp"

namespace bedload {

inline constexpr const char* kWorkflowFormat = "bedload-workflow/1";

struct BEDLOAD_API WorkflowParameter {
  std::string name;
  YAML::Node value;  // the default, or the --set override
  std::string unit;
  std::string doc;
  SourceLocation where;
  bool overridden = false;
};

struct BEDLOAD_API ComponentInstance {
  std::string name;
  Kind kind = Kind::Stage;
  const TypeInfo* type = nullptr;
  ParamSet params;
  SourceLocation where;
  std::shared_ptr<Component> object;  // keeps its plugin library loaded
};

struct BEDLOAD_API Edge {
  std::string from_component, from_port, to_component, to_port;
  int lag = 0;  // > 0: the consumer reads the value of an earlier step (breaks cycles)
};

struct BEDLOAD_API ScheduleEntry {
  enum class When { Start, Every, End };
  When when = When::Every;
  std::int64_t every = 1;        // base steps between calls, for `every: N`
  std::optional<double> period;  // simulated seconds between calls, for `every: T s` (`every` then unused)
  std::vector<std::string> run;
  // "every 200 steps", "every 0.01 s", "at start" or "at end".
  std::string describe() const;
};

struct BEDLOAD_API RunSettings {
  bool auto_time_step = true;
  double time_step = 0.0;  // resolved base step (s)
  std::string time_step_reason;
  double end_time = 0.0;  // simulated seconds
  std::uint64_t seed = 0;
};

// A constant of the `physics:` block and where it was declared.
struct BEDLOAD_API SceneConstant {
  double value = 0.0;
  SourceLocation where;
};

// A --set NAME=VALUE (workflow parameter) or COMPONENT.PARAM=VALUE.
struct BEDLOAD_API Override {
  std::string key;
  std::string value;
};

BEDLOAD_API std::vector<Override> parseOverrides(const std::vector<std::string>& arguments, Diagnostics& diagnostics);

class BEDLOAD_API Workflow {
 public:
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::vector<WorkflowParameter> parameters;
  std::map<std::string, SceneConstant> physics;  // the scene's constants, declared once
  std::vector<LoadedPlugin> plugins;
  std::vector<ComponentInstance> components;  // in construction order
  std::vector<Edge> edges;
  std::vector<ScheduleEntry> schedule;
  RunSettings run;

  const ComponentInstance* find(const std::string& component) const;
  std::vector<std::string> parameterNames() const;
  // Names of the components, or of those of one kind.
  std::vector<std::string> componentNames(std::optional<Kind> kind = std::nullopt) const;
  // Scheduled nodes in execution order (start entries, then every, then end).
  std::vector<std::string> nodesInGraphOrder() const;
  // The workflow after defaults and overrides, typed, for the outputs.
  nlohmann::json resolved() const;
};

// The constants a `physics:` block may state (a parameter's scene_constant may
// also be density_ratio, derived as grain_density / fluid_density).
BEDLOAD_API const std::vector<ParamSpec>& sceneConstants();

// Loads, validates and constructs a workflow; throws InputError with every
// problem found. The registry receives the types of the plugins it loads.
BEDLOAD_API Workflow loadWorkflow(const std::filesystem::path& file, const std::vector<Override>& overrides,
                                  Registry& registry);

}  // namespace bedload
