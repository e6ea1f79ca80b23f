// The graph of port edges, the schedule and the run settings.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "loader_context.hpp"

namespace bedload::detail {

namespace {

const std::vector<std::string> kEdgeKeys = {"from", "to", "lag"};
const std::vector<std::string> kScheduleKeys = {"every", "at", "run"};
const std::vector<std::string> kRunKeys = {"time_step", "end_time", "seed"};

struct PortRef {
  std::string component;
  std::string port;
};

std::optional<PortRef> parsePortRef(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  const std::string& text = node.Scalar();
  const auto dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) return std::nullopt;
  return PortRef{text.substr(0, dot), text.substr(dot + 1)};
}

// Resolves `component.port` on the outputs (or inputs) of a node; reports what is wrong.
const PortSpec* resolvePort(LoaderContext& context, const YAML::Node& node, const std::string& path, bool output,
                            PortRef& ref) {
  const auto parsed = parsePortRef(node);
  if (!parsed) {
    context.error(node, path, "expected COMPONENT.PORT, got " + describeNode(node));
    return nullptr;
  }
  ref = *parsed;
  const ComponentInstance* instance = context.workflow().find(ref.component);
  if (instance == nullptr) {
    context.error(node, path, "no component named '" + ref.component + "'");
    return nullptr;
  }
  if (!isNodeKind(instance->kind)) {
    context.error(node, path,
                  "'" + ref.component + "' is a " + toString(instance->kind) +
                      ": closures have no ports; reference it from a stage's parameter instead");
    return nullptr;
  }
  const Ports& ports = instance->type->ports;
  const PortSpec* spec = output ? ports.findOutput(ref.port) : ports.findInput(ref.port);
  if (spec == nullptr) {
    std::vector<std::string> names;
    for (const auto& port : output ? ports.outputs : ports.inputs) names.push_back(port.name + " (" + port.data_type + ")");
    context.error(node, path,
                  std::string(output ? "no output port '" : "no input port '") + ref.port + "' on " +
                      instance->type->name + "; its " + (output ? "outputs" : "inputs") + ": " + joinNames(names));
  }
  return spec;
}

void readEdge(LoaderContext& context, const YAML::Node& item, const std::string& path,
              std::set<std::string>& connected_inputs) {
  if (!item.IsMap()) {
    context.error(item, path, "expected {from: COMPONENT.PORT, to: COMPONENT.PORT, lag: N}");
    return;
  }
  context.checkKeys(item, path, kEdgeKeys, {"from", "to"});
  if (!item["from"] || !item["to"]) return;
  PortRef from, to;
  const PortSpec* out = resolvePort(context, item["from"], path + ".from", true, from);
  const PortSpec* in = resolvePort(context, item["to"], path + ".to", false, to);
  Edge edge{from.component, from.port, to.component, to.port, 0};
  if (const auto lag = item["lag"]) {
    const auto value = scalarAsInt(lag);
    if (!value || *value < 0) context.error(lag, path + ".lag", "expected a whole number of steps >= 0, got " + describeNode(lag));
    else edge.lag = static_cast<int>(*value);
  }
  if (out == nullptr || in == nullptr) return;
  if (out->data_type != in->data_type) {
    context.error(item, path,
                  "port type mismatch: " + from.component + "." + from.port + " gives " + out->data_type + " but " +
                      to.component + "." + to.port + " takes " + in->data_type);
    return;
  }
  const std::string input_key = to.component + "." + to.port;
  if (connected_inputs.count(input_key) != 0) {
    context.error(item, path, "input " + input_key + " is already connected (an input takes one edge)");
    return;
  }
  connected_inputs.insert(input_key);
  context.workflow().edges.push_back(edge);
}

void reportUnconnectedInputs(LoaderContext& context, const std::set<std::string>& connected) {
  for (const auto& instance : context.workflow().components)
    for (const auto& port : instance.type->ports.inputs)
      if (!port.optional && connected.count(instance.name + "." + port.name) == 0)
        context.diagnostics().add(instance.where, "components." + instance.name,
                                  "input port '" + port.name + "' (" + port.data_type +
                                      ") is not connected; add an edge {from: ..., to: " + instance.name + "." +
                                      port.name + "} to graph:");
}

// Depth-first search for a cycle among unlagged edges; reports the first one.
void checkCycles(LoaderContext& context, const YAML::Node& graph) {
  const auto& edges = context.workflow().edges;
  std::map<std::string, std::vector<std::size_t>> outgoing;
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (edges[i].lag == 0) outgoing[edges[i].from_component].push_back(i);
  std::map<std::string, int> state;  // 0 new, 1 on the stack, 2 done
  std::vector<std::string> stack;
  std::function<bool(const std::string&)> visit = [&](const std::string& node) {
    state[node] = 1;
    stack.push_back(node);
    for (const std::size_t i : outgoing[node]) {
      const std::string& next = edges[i].to_component;
      if (state[next] == 1) {
        std::string cycle;
        for (auto it = std::find(stack.begin(), stack.end(), next); it != stack.end(); ++it) cycle += *it + " -> ";
        context.error(graph, "graph",
                      "cycle without a lagged edge: " + cycle + next +
                          "; mark the coupling edge with `lag: 1` (its consumer then reads the previous step's value)");
        return true;
      }
      if (state[next] == 0 && visit(next)) return true;
    }
    stack.pop_back();
    state[node] = 2;
    return false;
  };
  for (const auto& instance : context.workflow().components)
    if (state[instance.name] == 0 && visit(instance.name)) return;
}

// `every: N` (base steps) or `every: T s` (simulated seconds; T may be a ${...}).
bool readEvery(LoaderContext& context, const YAML::Node& every, const std::string& path, ScheduleEntry& entry) {
  static const std::regex in_seconds(R"(^(.*\S)\s+s$)");
  std::smatch match;
  const std::string text = every.IsScalar() ? every.Scalar() : std::string();
  if (std::regex_match(text, match, in_seconds)) {
    const ResolvedNode resolved = context.substituteText(every, match[1], path);
    if (!resolved.node.IsDefined()) return false;
    const auto seconds = scalarAsDouble(resolved.node);
    if (!seconds || !std::isfinite(*seconds) || *seconds <= 0.0) {
      context.error(every, path, "expected a simulated time > 0 in seconds, as `1.0e-2 s`, got " + describeNode(every) +
                                     resolved.origin);
      return false;
    }
    entry.period = *seconds;
    return true;
  }
  const ResolvedNode resolved = context.substitute(every, path);
  if (!resolved.node.IsDefined()) return false;
  const auto steps = scalarAsInt(resolved.node);
  if (!steps || *steps < 1) {
    context.error(every, path,
                  "expected a whole number of base steps >= 1, or a simulated time in seconds as `1.0e-2 s`, got " +
                      describeNode(resolved.node) + resolved.origin);
    return false;
  }
  entry.every = *steps;
  return true;
}

std::optional<ScheduleEntry> readScheduleEntry(LoaderContext& context, const YAML::Node& item, const std::string& path) {
  if (!item.IsMap()) {
    context.error(item, path, "expected {every: N, run: [COMPONENTS]}, {every: T s, run: [...]} or {at: start|end, run: [...]}");
    return std::nullopt;
  }
  context.checkKeys(item, path, kScheduleKeys, {"run"});
  ScheduleEntry entry;
  if (item["every"] && item["at"]) {
    context.error(item, path, "give either `every` or `at`, not both");
    return std::nullopt;
  }
  if (const auto every = item["every"]) {
    if (!readEvery(context, every, path + ".every", entry)) return std::nullopt;
  } else if (const auto at = item["at"]) {
    if (!at.IsScalar() || (at.Scalar() != "start" && at.Scalar() != "end")) {
      context.error(at, path + ".at", "expected start or end, got " + describeNode(at));
      return std::nullopt;
    }
    entry.when = at.Scalar() == "start" ? ScheduleEntry::When::Start : ScheduleEntry::When::End;
  }
  const YAML::Node run = item["run"];
  if (!run || !run.IsSequence()) {
    if (run) context.error(run, path + ".run", "expected a list of component names");
    return std::nullopt;
  }
  for (std::size_t i = 0; i < run.size(); ++i) entry.run.push_back(run[i].IsScalar() ? run[i].Scalar() : "");
  return entry;
}

void checkScheduledNames(LoaderContext& context, const YAML::Node& schedule) {
  std::map<std::string, std::string> scheduled_at;
  const auto& workflow = context.workflow();
  for (std::size_t e = 0; e < workflow.schedule.size(); ++e) {
    const auto& run = workflow.schedule[e].run;
    const YAML::Node run_node = schedule[e]["run"];
    for (std::size_t i = 0; i < run.size(); ++i) {
      const std::string path = indexPath(indexPath("schedule", e) + ".run", i);
      const ComponentInstance* instance = workflow.find(run[i]);
      if (instance == nullptr) {
        context.error(run_node[i], path,
                      "no component named '" + run[i] + "'" + didYouMean(run[i], workflow.componentNames()));
      } else if (!isNodeKind(instance->kind)) {
        context.error(run_node[i], path,
                      "'" + run[i] + "' is a " + toString(instance->kind) + " (a closure): it is not scheduled");
      } else if (auto [it, inserted] = scheduled_at.emplace(run[i], path); !inserted) {
        context.error(run_node[i], path, "'" + run[i] + "' is already scheduled at " + it->second);
      }
    }
  }
  for (const auto& instance : workflow.components)
    if (isNodeKind(instance.kind) && scheduled_at.count(instance.name) == 0)
      context.diagnostics().add(instance.where, "components." + instance.name,
                                "node '" + instance.name + "' is never run: add it to a schedule entry");
}

// An unlagged edge needs its producer to run before its consumer within a step.
// A lagged one is not buffered: the schedule provides the previous step's value
// by running the consumer first, so that order is required (and lag 1 only).
void checkScheduleOrder(LoaderContext& context, const YAML::Node& schedule) {
  const auto order = context.workflow().nodesInGraphOrder();
  auto position = [&order](const std::string& name) {
    return static_cast<std::size_t>(std::find(order.begin(), order.end(), name) - order.begin());
  };
  for (const auto& edge : context.workflow().edges) {
    if (position(edge.to_component) == order.size() || position(edge.from_component) == order.size())
      continue;  // unscheduled: reported already
    const std::string name = edge.from_component + "." + edge.from_port + " -> " + edge.to_component + "." + edge.to_port;
    if (edge.lag > 1)
      context.error(schedule, "schedule",
                    fmt::format("the edge {} has lag {}: only lag 1 (the previous step's value) is supported", name,
                                edge.lag));
    if (edge.lag == 1 && position(edge.from_component) < position(edge.to_component))
      context.error(schedule, "schedule",
                    "the edge " + name + " is marked `lag: 1`, but '" + edge.from_component + "' runs before '" +
                        edge.to_component + "', which would read this step's value; run '" + edge.to_component +
                        "' first or drop the lag");
    if (edge.lag > 0 || position(edge.from_component) < position(edge.to_component)) continue;
    context.error(schedule, "schedule",
                  "'" + edge.to_component + "' runs before '" + edge.from_component + "', which produces its input " +
                      edge.to_port + "; run '" + edge.from_component + "' first or mark the edge `lag: 1`");
  }
}

}  // namespace

void readGraph(LoaderContext& context, const YAML::Node& root) {
  const YAML::Node graph = root["graph"];
  if (graph && !graph.IsSequence() && !graph.IsNull()) {
    context.error(graph, "graph", "expected a list of edges {from: COMPONENT.PORT, to: COMPONENT.PORT}");
    return;
  }
  const bool has_edges = graph && graph.IsSequence();
  std::set<std::string> connected;
  if (has_edges)
    for (std::size_t i = 0; i < graph.size(); ++i) readEdge(context, graph[i], indexPath("graph", i), connected);
  reportUnconnectedInputs(context, connected);
  if (has_edges) checkCycles(context, graph);
}

void readSchedule(LoaderContext& context, const YAML::Node& root) {
  const YAML::Node schedule = root["schedule"];
  if (!schedule) return;
  if (!schedule.IsSequence()) {
    context.error(schedule, "schedule", "expected a list of {every: N, run: [COMPONENTS]}");
    return;
  }
  bool complete = true;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    auto entry = readScheduleEntry(context, schedule[i], indexPath("schedule", i));
    if (entry) context.workflow().schedule.push_back(std::move(*entry));
    else complete = false;
  }
  if (!complete) return;
  checkScheduledNames(context, schedule);
  checkScheduleOrder(context, schedule);
}

void readRunSettings(LoaderContext& context, const YAML::Node& root) {
  const YAML::Node run = root["run"];
  if (!run) return;
  if (!run.IsMap()) {
    context.error(run, "run", "expected {time_step: auto|SECONDS, end_time: SECONDS, seed: N}");
    return;
  }
  context.checkKeys(run, "run", kRunKeys, {"end_time"});
  RunSettings& settings = context.workflow().run;
  if (const auto node = run["time_step"]) {
    const auto resolved = context.substitute(node, "run.time_step");
    const auto value = scalarAsDouble(resolved.node);
    const bool is_auto = resolved.node.IsScalar() && resolved.node.Scalar() == "auto";
    if (resolved.node.IsDefined() && !is_auto && (!value || !(*value > 0.0)))  // undefined: reported already
      context.error(node, "run.time_step", "expected auto or a time step > 0 s, got " + describeNode(resolved.node) + resolved.origin);
    settings.auto_time_step = is_auto;
    if (value) settings.time_step = *value;
  }
  if (const auto node = run["end_time"]) {
    const auto resolved = context.substitute(node, "run.end_time");
    const auto value = scalarAsDouble(resolved.node);
    if (value && *value > 0.0) settings.end_time = *value;
    else if (resolved.node.IsDefined())
      context.error(node, "run.end_time", "expected a simulated time > 0 s, got " + describeNode(resolved.node) + resolved.origin);
  }
  if (const auto node = run["seed"]) {
    const auto resolved = context.substitute(node, "run.seed");
    const auto value = scalarAsInt(resolved.node);
    if (value && *value >= 0) settings.seed = static_cast<std::uint64_t>(*value);
    else if (resolved.node.IsDefined())
      context.error(node, "run.seed", "expected a whole number >= 0, got " + describeNode(resolved.node) + resolved.origin);
  }
}

}  // namespace bedload::detail
