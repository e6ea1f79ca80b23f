// Internal to the workflow loader: `${...}` arithmetic on workflow parameters,
// e.g. `end_time: "${spinup_time + average_time}"`. Numbers, parameter names,
// + - * /, unary minus and parentheses, with the usual precedence.
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace bedload::detail {

// The number a name stands for, or nullopt with `error` set (unknown, not a number).
using NameLookup = std::function<std::optional<double>(const std::string& name, std::string& error)>;

// Evaluates `text`; on failure returns nullopt with `error` saying what is wrong and where.
std::optional<double> evaluateExpression(const std::string& text, const NameLookup& lookup, std::string& error);

}  // namespace bedload::detail
