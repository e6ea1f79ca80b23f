// JSON Schemas (draft-07) generated from the parameter declarations: one per
// registered type, and the workflow envelope that refers to them, so that an
// editor with a YAML language server completes and checks a workflow.
#include <map>

#include "bedload/workflow/workflow.hpp"
#include "bedload/workflow/yaml_values.hpp"
#include "commands.hpp"

namespace bedload::app {

namespace {

using nlohmann::json;

const json kSubstitution = {{"type", "string"},
                            {"pattern", "^\\$\\{[^}]+\\}$"},
                            {"description", "a workflow parameter ${name}, or arithmetic on them ${a + b}"}};
const char* kIdentifier = "^[A-Za-z_][A-Za-z0-9_]*$";

json valueSchema(const ParamSpec& spec) {
  json number = {{"type", spec.type == ParamType::Int ? "integer" : "number"}};
  if (spec.min) number[spec.min_exclusive ? "exclusiveMinimum" : "minimum"] = *spec.min;
  if (spec.max) number[spec.max_exclusive ? "exclusiveMaximum" : "maximum"] = *spec.max;
  switch (spec.type) {
    case ParamType::Bool: return {{"type", "boolean"}};
    case ParamType::Int:
    case ParamType::Double: return number;
    case ParamType::String: return {{"type", "string"}};
    case ParamType::Choice: return {{"enum", spec.choices}};
    case ParamType::Reference: return {{"type", "string"}, {"pattern", kIdentifier}};
    case ParamType::Vector3:
      return {{"type", "array"}, {"items", number}, {"minItems", 3}, {"maxItems", 3}};
    case ParamType::DoubleList: return {{"type", "array"}, {"items", number}};
  }
  return json::object();
}

json paramSchema(const ParamSpec& spec) {
  std::string description = spec.doc;
  if (!spec.unit.empty()) description += " [" + spec.unit + "]";
  if (spec.reference_kind) description += " (name of a " + toString(*spec.reference_kind) + " component)";
  json schema = {{"description", description}, {"anyOf", {valueSchema(spec), kSubstitution}}};
  if (spec.default_value) schema["default"] = toJson(*spec.default_value);
  return schema;
}

std::string typeSchemaFile(const TypeInfo& info) { return "types/" + toString(info.kind) + "." + info.name + ".schema.json"; }

json typeSchema(const TypeInfo& info) {
  json properties = json::object();
  json required = json::array();
  for (const auto& spec : info.params.specs()) {
    properties[spec.name] = paramSchema(spec);
    if (spec.required()) required.push_back(spec.name);
  }
  json schema = {{"$schema", "http://json-schema.org/draft-07/schema#"},
                 {"title", toString(info.kind) + " " + info.name},
                 {"description", info.params.doc()},
                 {"type", "object"},
                 {"properties", properties},
                 {"additionalProperties", false}};
  if (!required.empty()) schema["required"] = required;
  return schema;
}

json componentSchema(const Registry& registry) {
  std::map<Kind, json> types_by_kind;
  json cases = json::array();
  for (const auto* info : registry.all()) {
    types_by_kind[info->kind].push_back(info->name);
    cases.push_back({{"if", {{"properties", {{"kind", {{"const", toString(info->kind)}}}, {"type", {{"const", info->name}}}}},
                             {"required", {"kind", "type"}}}},
                     {"then", {{"properties", {{"params", {{"$ref", typeSchemaFile(*info)}}}}}}}});
  }
  for (const auto& [kind, names] : types_by_kind)
    cases.push_back({{"if", {{"properties", {{"kind", {{"const", toString(kind)}}}}}, {"required", {"kind"}}}},
                     {"then", {{"properties", {{"type", {{"enum", names}}}}}}}});
  return {{"type", "object"},
          {"required", {"kind", "type"}},
          {"additionalProperties", false},
          {"properties",
           {{"kind", {{"enum", kindNames()}, {"description", "what role the component plays"}}},
            {"type", {{"type", "string"}, {"description", "the registered type (see `bedload plugins`)"}}},
            {"params", {{"type", "object"}, {"description", "the type's parameters"}}},
            {"own_physics",
             {{"type", "array"},
              {"items", {{"type", "string"}}},
              {"description", "scene constants this component sets for itself, not from physics:"}}}}},
          {"allOf", cases}};
}

json scheduleEntrySchema() {
  const json run = {{"type", "array"}, {"items", {{"type", "string"}, {"pattern", kIdentifier}}}, {"minItems", 1}};
  const json seconds = {{"type", "string"}, {"pattern", R"(^\S.*\s+s$)"}};
  const json every = {{"anyOf", {{{"type", "integer"}, {"minimum", 1}}, seconds, kSubstitution}},
                      {"description", "run every N base steps, or every T of simulated time (`1.0e-2 s`)"}};
  return {{"type", "object"},
          {"additionalProperties", false},
          {"required", {"run"}},
          {"properties",
           {{"every", every},
            {"at", {{"enum", {"start", "end"}}, {"description", "run once, before the first or after the last step"}}},
            {"run", run}}},
          {"not", {{"required", {"every", "at"}}}}};
}

json physicsSchema() {
  json properties = json::object();
  for (const auto& spec : sceneConstants()) properties[spec.name] = paramSchema(spec);
  return {{"type", "object"},
          {"additionalProperties", false},
          {"description", "the scene's constants, declared once; components read them"},
          {"properties", properties}};
}

json envelopeSchema(const Registry& registry) {
  const json port = {{"type", "string"}, {"pattern", "^[A-Za-z_][A-Za-z0-9_]*\\.[A-Za-z_][A-Za-z0-9_]*$"}};
  const json positive_time = {{"anyOf", {{{"type", "number"}, {"exclusiveMinimum", 0}}, kSubstitution}}};
  const json parameter = {{"type", "object"},
                          {"additionalProperties", false},
                          {"required", {"default"}},
                          {"properties", {{"default", json::object()}, {"unit", {{"type", "string"}}}, {"doc", {{"type", "string"}}}}}};
  return {
      {"$schema", "http://json-schema.org/draft-07/schema#"},
      {"$id", "workflow.schema.json"},
      {"title", "bedload workflow"},
      {"type", "object"},
      {"additionalProperties", false},
      // A workflow of its own, or `extends: BASE` with other parameter defaults.
      {"anyOf",
       {{{"required", {"format", "components", "schedule", "run"}}, {"not", {{"required", {"extends"}}}}},
        {{"required", {"format", "extends"}},
         {"propertyNames", {{"enum", {"format", "extends", "name", "description", "parameters"}}}}}}},
      {"definitions", {{"component", componentSchema(registry)}, {"schedule_entry", scheduleEntrySchema()}}},
      {"properties",
       {{"format", {{"const", kWorkflowFormat}}},
        {"extends", {{"type", "string"}}},
        {"name", {{"type", "string"}}},
        {"description", {{"type", "string"}}},
        {"parameters", {{"type", "object"}, {"additionalProperties", parameter}}},
        {"physics", physicsSchema()},
        {"plugins", {{"type", "array"}, {"items", {{"type", "string"}}}}},
        {"components", {{"type", "object"}, {"additionalProperties", {{"$ref", "#/definitions/component"}}}}},
        {"graph",
         {{"type", "array"},
          {"items",
           {{"type", "object"},
            {"additionalProperties", false},
            {"required", {"from", "to"}},
            {"properties", {{"from", port}, {"to", port}, {"lag", {{"type", "integer"}, {"minimum", 0}}}}}}}}},
        {"schedule", {{"type", "array"}, {"items", {{"$ref", "#/definitions/schedule_entry"}}}}},
        {"run",
         {{"type", "object"},
          {"additionalProperties", false},
          {"required", {"end_time"}},
          {"properties",
           {{"time_step", {{"anyOf", {{{"const", "auto"}}, {{"type", "number"}, {"exclusiveMinimum", 0}}, kSubstitution}}}},
            {"end_time", positive_time},
            {"seed", {{"anyOf", {{{"type", "integer"}, {"minimum", 0}}, kSubstitution}}}}}}}}}}};
}

}  // namespace

std::vector<std::pair<std::string, json>> generateSchemas(const Registry& registry) {
  std::vector<std::pair<std::string, json>> schemas;
  schemas.emplace_back("workflow.schema.json", envelopeSchema(registry));
  for (const auto* info : registry.all()) schemas.emplace_back(typeSchemaFile(*info), typeSchema(*info));
  return schemas;
}

}  // namespace bedload::app
