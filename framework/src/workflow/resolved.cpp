// The resolved workflow: every value after defaults and overrides, typed.
#include <fmt/format.h>

#include "bedload/workflow/workflow.hpp"
#include "bedload/workflow/yaml_values.hpp"

namespace bedload {

namespace {

nlohmann::json scheduleJson(const std::vector<ScheduleEntry>& schedule) {
  auto entries = nlohmann::json::array();
  for (const auto& entry : schedule) {
    nlohmann::json item;
    if (entry.period) item["every"] = fmt::format("{} s", *entry.period);  // shortest text that reads back exactly
    else if (entry.when == ScheduleEntry::When::Every) item["every"] = entry.every;
    else item["at"] = entry.when == ScheduleEntry::When::Start ? "start" : "end";
    item["run"] = entry.run;
    entries.push_back(item);
  }
  return entries;
}

}  // namespace

std::string ScheduleEntry::describe() const {
  switch (when) {
    case When::Start: return "at start";
    case When::End: return "at end";
    case When::Every: break;
  }
  if (period) return fmt::format("every {:.4g} s", *period);
  return every == 1 ? std::string("every step") : fmt::format("every {} steps", every);
}

nlohmann::json Workflow::resolved() const {
  nlohmann::json root;
  root["format"] = kWorkflowFormat;
  root["name"] = name;
  root["file"] = std::filesystem::absolute(file).string();
  auto& parameter_values = root["parameters"] = nlohmann::json::object();
  for (const auto& parameter : parameters)
    parameter_values[parameter.name] = {{"value", toJson(parameter.value)}, {"unit", parameter.unit},
                                        {"overridden", parameter.overridden}};
  auto& physics_values = root["physics"] = nlohmann::json::object();
  for (const auto& [constant, declared] : physics) physics_values[constant] = declared.value;
  auto& plugin_list = root["plugins"] = nlohmann::json::array();
  for (const auto& plugin : plugins)
    plugin_list.push_back({{"name", plugin.name}, {"version", plugin.version}, {"file", plugin.file.string()}});
  auto& component_map = root["components"] = nlohmann::json::object();
  for (const auto& instance : components) {
    auto params = nlohmann::json::object();
    for (const auto& [key, value] : instance.params.values()) params[key] = toJson(value);
    component_map[instance.name] = {
        {"kind", toString(instance.kind)}, {"type", instance.type->name}, {"plugin", instance.type->plugin},
        {"params", params}};
  }
  auto& edge_list = root["graph"] = nlohmann::json::array();
  for (const auto& edge : edges)
    edge_list.push_back({{"from", edge.from_component + "." + edge.from_port},
                         {"to", edge.to_component + "." + edge.to_port},
                         {"lag", edge.lag}});
  root["schedule"] = scheduleJson(schedule);
  root["run"] = {{"time_step", run.time_step},
                 {"time_step_auto", run.auto_time_step},
                 {"time_step_reason", run.time_step_reason},
                 {"end_time", run.end_time},
                 {"seed", run.seed}};
  return root;
}

}  // namespace bedload
