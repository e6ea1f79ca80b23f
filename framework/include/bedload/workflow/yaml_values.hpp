// Strict conversion of YAML scalars and sequences to typed parameter values
// (YAML 1.2 style: `true`/`false` only, quoted scalars are strings).
#pragma once

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bedload/core/diagnostics.hpp"
#include "bedload/core/export.hpp"
#include "bedload/core/params.hpp"

namespace bedload {

BEDLOAD_API SourceLocation locationOf(const YAML::Node& node, const std::string& file);
BEDLOAD_API std::optional<double> scalarAsDouble(const YAML::Node& node);
BEDLOAD_API std::optional<std::int64_t> scalarAsInt(const YAML::Node& node);
BEDLOAD_API std::optional<bool> scalarAsBool(const YAML::Node& node);
// What the node holds, for messages: "the string 'abc'", "a list", ...
BEDLOAD_API std::string describeNode(const YAML::Node& node);
// Converts to the declared type; on failure returns nullopt and sets `error`.
BEDLOAD_API std::optional<ParamValue> convertValue(const ParamSpec& spec, const YAML::Node& node, std::string& error);
// A typed JSON value for a YAML node (numbers, booleans, strings, lists, maps).
BEDLOAD_API nlohmann::json toJson(const YAML::Node& node);
BEDLOAD_API nlohmann::json toJson(const ParamValue& value);
// Adds a diagnostic for every key that a mapping of the document holds twice
// (yaml-cpp keeps both and a lookup takes the first), naming both lines. A node
// reached again through an alias is walked once.
BEDLOAD_API void reportDuplicateKeys(const YAML::Node& document, const std::string& file, Diagnostics& diagnostics);

}  // namespace bedload
