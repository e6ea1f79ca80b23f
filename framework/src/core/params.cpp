#include "bedload/core/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bedload/core/component.hpp"
#include "bedload/core/diagnostics.hpp"

namespace bedload {

std::string toString(ParamType type) {
  switch (type) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::Choice: return "choice";
    case ParamType::Vector3: return "vector3";
    case ParamType::DoubleList: return "list of double";
    case ParamType::Reference: return "reference";
  }
  return "?";
}

std::string formatValue(const ParamValue& value) {
  std::ostringstream out;
  out.precision(15);
  std::visit(
      [&out](const auto& v) {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, bool>) {
          out << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<V, Eigen::Vector3d>) {
          out << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
        } else if constexpr (std::is_same_v<V, std::vector<double>>) {
          out << '[';
          for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
          out << ']';
        } else {
          out << v;
        }
      },
      value);
  return out.str();
}

namespace {

std::string formatBound(double bound) {
  std::ostringstream out;
  out.precision(15);
  out << bound;
  return out.str();
}

std::vector<double> numbersIn(const ParamValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return {*d};
  if (const auto* i = std::get_if<std::int64_t>(&value)) return {static_cast<double>(*i)};
  if (const auto* v = std::get_if<Eigen::Vector3d>(&value)) return {v->x(), v->y(), v->z()};
  if (const auto* l = std::get_if<std::vector<double>>(&value)) return *l;
  return {};
}

}  // namespace

std::string ParamSpec::rangeText() const {
  if (type == ParamType::Choice) return "one of " + joinNames(choices);
  if (!min && !max) return "";
  std::string text = min ? (min_exclusive ? "(" : "[") + formatBound(*min) : "(-inf";
  text += ", ";
  text += max ? formatBound(*max) + (max_exclusive ? ")" : "]") : "+inf)";
  return text;
}

std::string ParamSpec::rangeViolationWithUnit(const ParamValue& value) const {
  const std::string violation = rangeViolation(value);
  const bool has_unit = !unit.empty() && unit != "1";
  return violation.empty() || !has_unit ? violation : violation + " " + unit;
}

std::string ParamSpec::rangeViolation(const ParamValue& value) const {
  if (type == ParamType::Choice) {
    const auto& text = std::get<std::string>(value);
    for (const auto& choice : choices)
      if (choice == text) return "";
    return "'" + text + "' is not a valid choice; expected one of " + joinNames(choices);
  }
  for (double number : numbersIn(value)) {
    if (!std::isfinite(number)) return "value must be finite";
    const bool below = min && (min_exclusive ? number <= *min : number < *min);
    const bool above = max && (max_exclusive ? number >= *max : number > *max);
    if (below || above) return "value " + formatBound(number) + " is out of range " + rangeText();
  }
  return "";
}

ParamSpecBuilder& ParamSpecBuilder::unit(std::string unit) {
  spec_.unit = std::move(unit);
  return *this;
}
ParamSpecBuilder& ParamSpecBuilder::defaultValue(ParamValue value) {
  spec_.default_value = std::move(value);
  return *this;
}
ParamSpecBuilder& ParamSpecBuilder::optional() {
  spec_.optional = true;
  return *this;
}
ParamSpecBuilder& ParamSpecBuilder::atLeast(double bound) {
  spec_.min = bound;
  spec_.min_exclusive = false;
  return *this;
}
ParamSpecBuilder& ParamSpecBuilder::greaterThan(double bound) {
  spec_.min = bound;
  spec_.min_exclusive = true;
  return *this;
}
ParamSpecBuilder& ParamSpecBuilder::atMost(double bound) {
  spec_.max = bound;
  spec_.max_exclusive = false;
  return *this;
}
ParamSpecBuilder& ParamSpecBuilder::lessThan(double bound) {
  spec_.max = bound;
  spec_.max_exclusive = true;
  return *this;
}

ParamSpecBuilder& ParamSpecBuilder::sceneConstant(std::string name) {
  spec_.scene_constant = std::move(name);
  return *this;
}

ParamSpecBuilder ParamDecl::add(std::string name, ParamType type, std::string doc) {
  if (find(name) != nullptr) throw std::logic_error("parameter '" + name + "' declared twice");
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.doc = std::move(doc);
  specs_.push_back(std::move(spec));
  return ParamSpecBuilder(specs_.back());
}

ParamSpecBuilder ParamDecl::addBool(std::string name, std::string doc) {
  return add(std::move(name), ParamType::Bool, std::move(doc));
}
ParamSpecBuilder ParamDecl::addInt(std::string name, std::string doc) {
  return add(std::move(name), ParamType::Int, std::move(doc));
}
ParamSpecBuilder ParamDecl::addDouble(std::string name, std::string doc) {
  return add(std::move(name), ParamType::Double, std::move(doc));
}
ParamSpecBuilder ParamDecl::addString(std::string name, std::string doc) {
  return add(std::move(name), ParamType::String, std::move(doc));
}
ParamSpecBuilder ParamDecl::addChoice(std::string name, std::vector<std::string> choices, std::string doc) {
  auto builder = add(std::move(name), ParamType::Choice, std::move(doc));
  specs_.back().choices = std::move(choices);
  return builder;
}
ParamSpecBuilder ParamDecl::addVector3(std::string name, std::string doc) {
  return add(std::move(name), ParamType::Vector3, std::move(doc));
}
ParamSpecBuilder ParamDecl::addDoubleList(std::string name, std::string doc) {
  return add(std::move(name), ParamType::DoubleList, std::move(doc));
}
ParamSpecBuilder ParamDecl::addReference(std::string name, Kind kind, std::string doc) {
  auto builder = add(std::move(name), ParamType::Reference, std::move(doc));
  specs_.back().reference_kind = kind;
  return builder;
}

const ParamSpec* ParamDecl::find(const std::string& name) const {
  for (const auto& spec : specs_)
    if (spec.name == name) return &spec;
  return nullptr;
}

std::vector<std::string> ParamDecl::names() const {
  std::vector<std::string> result;
  for (const auto& spec : specs_) result.push_back(spec.name);
  return result;
}

std::string ParamDecl::unknownKeyMessage(const std::string& name, const std::string& type_name) const {
  if (const auto it = retired_.find(name); it != retired_.end())
    return "'" + name + "' is no longer a parameter of " + type_name + ": " + it->second;
  return "unknown parameter '" + name + "' of " + type_name + didYouMean(name, names()) +
         "; valid parameters: " + joinNames(names());
}

void ParamSet::set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }

void ParamSet::setReference(const std::string& name, std::string target, std::shared_ptr<Component> component) {
  values_[name] = std::move(target);
  references_[name] = std::move(component);
}

const ParamValue& ParamSet::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' was not declared or not set");
  return it->second;
}

template <class T>
static const T& typed(const ParamValue& value, const std::string& name) {
  const T* result = std::get_if<T>(&value);
  if (result == nullptr) throw std::logic_error("parameter '" + name + "' read with the wrong type");
  return *result;
}

bool ParamSet::getBool(const std::string& name) const { return typed<bool>(value(name), name); }
std::int64_t ParamSet::getInt(const std::string& name) const { return typed<std::int64_t>(value(name), name); }
double ParamSet::getDouble(const std::string& name) const { return typed<double>(value(name), name); }
const std::string& ParamSet::getString(const std::string& name) const {
  return typed<std::string>(value(name), name);
}
const Eigen::Vector3d& ParamSet::getVector3(const std::string& name) const {
  return typed<Eigen::Vector3d>(value(name), name);
}
const std::vector<double>& ParamSet::getDoubleList(const std::string& name) const {
  return typed<std::vector<double>>(value(name), name);
}

std::shared_ptr<Component> ParamSet::referencedComponent(const std::string& name) const {
  const auto it = references_.find(name);
  if (it == references_.end()) throw std::logic_error("parameter '" + name + "' is not a resolved reference");
  return it->second;
}

}  // namespace bedload
