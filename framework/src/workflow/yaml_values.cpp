#include "bedload/workflow/yaml_values.hpp"

#include <cerrno>
#include <cstdlib>
#include <map>
#include <set>

namespace bedload {

namespace {
bool isQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::optional<Eigen::Vector3d> asVector3(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 3) return std::nullopt;
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto component = scalarAsDouble(node[i]);
    if (!component) return std::nullopt;
    v[static_cast<Eigen::Index>(i)] = *component;
  }
  return v;
}

std::optional<std::vector<double>> asDoubleList(const YAML::Node& node) {
  if (!node.IsSequence()) return std::nullopt;
  std::vector<double> values;
  for (const auto& item : node) {
    const auto value = scalarAsDouble(item);
    if (!value) return std::nullopt;
    values.push_back(*value);
  }
  return values;
}
}  // namespace

SourceLocation locationOf(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined()) return {file, 0, 0};
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

std::optional<double> scalarAsDouble(const YAML::Node& node) {
  if (!node.IsScalar() || isQuoted(node)) return std::nullopt;
  const std::string& text = node.Scalar();
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return value;
}

std::optional<std::int64_t> scalarAsInt(const YAML::Node& node) {
  if (!node.IsScalar() || isQuoted(node)) return std::nullopt;
  const std::string& text = node.Scalar();
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return static_cast<std::int64_t>(value);
}

std::optional<bool> scalarAsBool(const YAML::Node& node) {
  if (!node.IsScalar() || isQuoted(node)) return std::nullopt;
  if (node.Scalar() == "true") return true;
  if (node.Scalar() == "false") return false;
  return std::nullopt;
}

std::string describeNode(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsMap()) return "a mapping";
  return (isQuoted(node) ? "the quoted string '" : "'") + node.Scalar() + "'";
}

std::optional<ParamValue> convertValue(const ParamSpec& spec, const YAML::Node& node, std::string& error) {
  const std::string got = "got " + describeNode(node);
  switch (spec.type) {
    case ParamType::Bool:
      if (auto v = scalarAsBool(node)) return ParamValue{*v};
      error = "expected true or false, " + got;
      return std::nullopt;
    case ParamType::Int:
      if (auto v = scalarAsInt(node)) return ParamValue{*v};
      error = "expected an integer, " + got;
      return std::nullopt;
    case ParamType::Double:
      if (auto v = scalarAsDouble(node)) return ParamValue{*v};
      error = "expected a number, " + got;
      return std::nullopt;
    case ParamType::String:
    case ParamType::Choice:
    case ParamType::Reference:
      if (node.IsScalar()) return ParamValue{node.Scalar()};
      error = std::string(spec.type == ParamType::Reference ? "expected a component name, "
                                                            : "expected a string, ") +
              got;
      return std::nullopt;
    case ParamType::Vector3:
      if (auto v = asVector3(node)) return ParamValue{*v};
      error = "expected a list of 3 numbers [x, y, z], " + got;
      return std::nullopt;
    case ParamType::DoubleList:
      if (auto v = asDoubleList(node)) return ParamValue{*v};
      error = "expected a list of numbers, " + got;
      return std::nullopt;
  }
  error = "unsupported parameter type";
  return std::nullopt;
}

nlohmann::json toJson(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return nullptr;
  if (node.IsSequence()) {
    auto array = nlohmann::json::array();
    for (const auto& item : node) array.push_back(toJson(item));
    return array;
  }
  if (node.IsMap()) {
    auto object = nlohmann::json::object();
    for (const auto& item : node) object[item.first.Scalar()] = toJson(item.second);
    return object;
  }
  if (auto i = scalarAsInt(node)) return *i;
  if (auto d = scalarAsDouble(node)) return *d;
  if (auto b = scalarAsBool(node)) return *b;
  return node.Scalar();
}

nlohmann::json toJson(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> nlohmann::json {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, Eigen::Vector3d>) {
          return nlohmann::json::array({v.x(), v.y(), v.z()});
        } else {
          return v;
        }
      },
      value);
}

namespace {

void walkForDuplicates(const YAML::Node& node, const std::string& path, const std::string& file,
                       Diagnostics& diagnostics, std::set<std::size_t>& walked) {
  if (!node.IsMap() && !node.IsSequence()) return;
  if (!walked.insert(node.Mark().pos).second) return;  // an alias of a node already walked
  const auto child = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (node.IsSequence()) {
    for (std::size_t k = 0; k < node.size(); ++k)
      walkForDuplicates(node[k], path + "[" + std::to_string(k) + "]", file, diagnostics, walked);
    return;
  }
  std::map<std::string, YAML::Mark> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) continue;
    const std::string& key = entry.first.Scalar();
    const auto [first, fresh] = seen.emplace(key, entry.first.Mark());
    if (!fresh)
      diagnostics.add(locationOf(entry.first, file), child(key),
                      "the key is given twice (first at line " + std::to_string(first->second.line + 1) +
                          "): a later value would be ignored; keep one");
    walkForDuplicates(entry.second, child(key), file, diagnostics, walked);
  }
}

}  // namespace

void reportDuplicateKeys(const YAML::Node& document, const std::string& file, Diagnostics& diagnostics) {
  std::set<std::size_t> walked;
  walkForDuplicates(document, "", file, diagnostics, walked);
}

}  // namespace bedload
