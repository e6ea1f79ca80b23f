// Construction after validation: components in reference order, port wiring,
// and the base time step from the nodes' stability limits.
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "bedload/runtime/simulation.hpp"
#include "loader_context.hpp"

namespace bedload::detail {

namespace {

// Creates the object; the deleter holds the plugin library so its code outlives the object.
std::shared_ptr<Component> createObject(const ComponentInstance& instance) {
  std::unique_ptr<Component> object = instance.type->factory(instance.params);
  std::shared_ptr<void> library = instance.type->library;
  std::shared_ptr<Component> shared(object.release(), [library](Component* component) { delete component; });
  shared->setName(instance.name);
  return shared;
}

std::vector<std::string> referencedNames(const ComponentInstance& instance) {
  std::vector<std::string> names;
  for (const auto& spec : instance.type->params.specs())
    if (spec.type == ParamType::Reference && instance.params.has(spec.name))  // an optional one may be left out
      names.push_back(instance.params.getString(spec.name));
  return names;
}

// Orders components so that every referenced component is built before its users.
std::vector<std::size_t> constructionOrder(LoaderContext& context) {
  auto& components = context.workflow().components;
  std::vector<std::size_t> order;
  std::vector<int> state(components.size(), 0);
  std::function<bool(std::size_t)> visit = [&](std::size_t i) {
    if (state[i] == 2) return true;
    if (state[i] == 1) {
      context.diagnostics().add(components[i].where, "components." + components[i].name,
                                "components reference each other in a cycle");
      return false;
    }
    state[i] = 1;
    for (const auto& target : referencedNames(components[i])) {
      for (std::size_t j = 0; j < components.size(); ++j)
        if (components[j].name == target && !visit(j)) return false;
    }
    state[i] = 2;
    order.push_back(i);
    return true;
  };
  for (std::size_t i = 0; i < components.size(); ++i)
    if (!visit(i)) return {};
  return order;
}

void construct(LoaderContext& context, ComponentInstance& instance) {
  for (const auto& spec : instance.type->params.specs()) {
    if (spec.type != ParamType::Reference || !instance.params.has(spec.name)) continue;
    const std::string target = instance.params.getString(spec.name);
    instance.params.setReference(spec.name, target, context.workflow().find(target)->object);
  }
  try {
    instance.object = createObject(instance);
  } catch (const std::exception& e) {
    context.diagnostics().add(instance.where, "components." + instance.name, e.what());
  }
}

// Edges in the order their producers run, so that data a node forwards from
// its input is connected before it is passed on.
std::vector<const Edge*> edgesInProducerOrder(const Workflow& workflow) {
  const auto order = workflow.nodesInGraphOrder();
  const auto position = [&order](const std::string& name) { return std::find(order.begin(), order.end(), name) - order.begin(); };
  std::vector<const Edge*> edges;
  for (const auto& edge : workflow.edges) edges.push_back(&edge);
  std::stable_sort(edges.begin(), edges.end(), [&](const Edge* a, const Edge* b) {
    return position(a->from_component) < position(b->from_component);
  });
  return edges;
}

void wire(LoaderContext& context) {
  auto& workflow = context.workflow();
  for (const Edge* edge_ptr : edgesInProducerOrder(workflow)) {
    const Edge& edge = *edge_ptr;
    auto* from = dynamic_cast<Node*>(workflow.find(edge.from_component)->object.get());
    auto* to = dynamic_cast<Node*>(workflow.find(edge.to_component)->object.get());
    auto data = from->output(edge.from_port);
    if (!data)
      throw PluginError("component '" + edge.from_component + "' (" + workflow.find(edge.from_component)->type->name +
                        ") declares output '" + edge.from_port + "' but does not provide it");
    const PortSpec* spec = workflow.find(edge.to_component)->type->ports.findInput(edge.to_port);
    to->connectInput(edge.to_port, std::move(data), spec ? spec->access : PortAccess::Read);
  }
}

void notifyConnected(LoaderContext& context) {
  for (auto& instance : context.workflow().components) {
    auto* node = dynamic_cast<Node*>(instance.object.get());
    if (!node) continue;
    try {
      node->connected();
    } catch (const std::invalid_argument& e) {
      context.diagnostics().add(instance.where, "components." + instance.name, e.what());
    }
  }
}

std::string formatSeconds(double seconds) {
  std::ostringstream out;
  out.precision(4);
  out << seconds << " s";
  return out.str();
}

const Node& nodeOf(const Workflow& workflow, const std::string& name) {
  return dynamic_cast<const Node&>(*workflow.find(name)->object);
}

// A timed entry (`every: T s`) bounds the base step by T, and each of its
// nodes must be stable over one call of about T.
void checkTimedEntry(LoaderContext& context, const YAML::Node& entry_node, const YAML::Node& time_step_node,
                     const ScheduleEntry& entry, double& recommended) {
  RunSettings& run = context.workflow().run;
  const double period = *entry.period;
  if (period < recommended) {
    recommended = period;
    run.time_step_reason = entry.describe() + " in the schedule";
  }
  if (!run.auto_time_step && run.time_step > period * (1.0 + 1e-12))
    context.error(time_step_node, "run.time_step",
                  "time step " + formatSeconds(run.time_step) + " is longer than the schedule entry `" +
                      entry.describe() + "`; use at most " + formatSeconds(period));
  for (const auto& name : entry.run) {
    const TimeStepLimit limit = nodeOf(context.workflow(), name).timeStepLimit();
    if (period > limit.stable * (1.0 + 1e-12))
      context.error(entry_node, "schedule",
                    "'" + name + "' is run " + entry.describe() + ", above its stable limit of " +
                        formatSeconds(limit.stable) + " per call (" + limit.reason + ")");
  }
}

void checkSteppedEntry(LoaderContext& context, const YAML::Node& where, const ScheduleEntry& entry,
                       double& recommended) {
  RunSettings& run = context.workflow().run;
  const double every = static_cast<double>(entry.every);
  for (const auto& name : entry.run) {
    const TimeStepLimit limit = nodeOf(context.workflow(), name).timeStepLimit();
    if (limit.recommended / every < recommended) {
      recommended = limit.recommended / every;
      run.time_step_reason = name + ": " + limit.reason;
    }
    if (!run.auto_time_step && run.time_step * every > limit.stable * (1.0 + 1e-12))
      context.error(where, "run.time_step",
                    "time step " + formatSeconds(run.time_step) + " is above the stable limit of '" + name + "' (" +
                        formatSeconds(limit.stable / every) + " per base step: " + limit.reason +
                        "); use at most that, or `auto` (" + formatSeconds(recommended) + ")");
  }
}

void resolveTimeStep(LoaderContext& context, const YAML::Node& root) {
  RunSettings& run = context.workflow().run;
  double recommended = std::numeric_limits<double>::infinity();
  const auto& schedule = context.workflow().schedule;
  const YAML::Node time_step_node = root["run"]["time_step"];
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (schedule[i].when != ScheduleEntry::When::Every) continue;
    if (schedule[i].period) checkTimedEntry(context, root["schedule"][i], time_step_node, schedule[i], recommended);
    else checkSteppedEntry(context, time_step_node, schedule[i], recommended);
  }
  if (run.auto_time_step) {
    if (!std::isfinite(recommended)) {
      context.error(root["run"], "run.time_step",
                    "`auto` needs a scheduled node with a time-step limit, and none has one; give the step in seconds");
      return;
    }
    run.time_step = recommended;
  }
  if (const std::string problem = stepCountProblem(run.end_time, run.time_step); !problem.empty())
    context.error(root["run"]["end_time"] ? root["run"]["end_time"] : root["run"], "run.end_time", problem);
}

}  // namespace

void constructComponents(LoaderContext& context, const YAML::Node& root) {
  const auto order = constructionOrder(context);
  if (!context.diagnostics().empty()) return;
  auto& components = context.workflow().components;
  for (const std::size_t i : order) construct(context, components[i]);
  if (!context.diagnostics().empty()) return;
  std::vector<ComponentInstance> ordered;
  for (const std::size_t i : order) ordered.push_back(std::move(components[i]));
  components = std::move(ordered);
  wire(context);
  notifyConnected(context);
  if (!context.diagnostics().empty()) return;
  resolveTimeStep(context, root);
}

}  // namespace bedload::detail
