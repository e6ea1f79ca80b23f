// Declared parameters (MOOSE's validParams pattern): each component type
// declares its parameters once -- name, type, unit, default or required,
// range or choices, doc -- and that one declaration drives validation, the
// `bedload plugins` listing and the generated JSON Schemas.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bedload/core/export.hpp"

namespace bedload {

class Component;
enum class Kind;

enum class ParamType { Bool, Int, Double, String, Choice, Vector3, DoubleList, Reference };

BEDLOAD_API std::string toString(ParamType type);

// A validated parameter value. Choice and reference values are stored as strings
// (the choice, or the referenced component's name).
using ParamValue = std::variant<bool, std::int64_t, double, std::string, Eigen::Vector3d, std::vector<double>>;

BEDLOAD_API std::string formatValue(const ParamValue& value);

struct BEDLOAD_API ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::string unit;  // SI unit, "1" for dimensionless, empty for non-numeric
  std::string doc;
  std::optional<ParamValue> default_value;  // no default means required, unless optional
  bool optional = false;                    // may be left out; the component sees !has(name)
  std::optional<double> min, max;           // applies to numbers and to each list element
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // for ParamType::Choice
  std::optional<Kind> reference_kind;  // for ParamType::Reference
  std::string scene_constant;          // the `physics:` constant it mirrors (gravity, slope, ...), or empty

  bool required() const { return !default_value.has_value() && !optional; }
  // Empty when the value is in range, else the reason.
  std::string rangeViolation(const ParamValue& value) const;
  // rangeViolation followed by the unit (when it has one), for messages.
  std::string rangeViolationWithUnit(const ParamValue& value) const;
  std::string rangeText() const;  // e.g. "(0, 1]" or "one of a, b"
};

// Fluent editing of one declared parameter.
class BEDLOAD_API ParamSpecBuilder {
 public:
  explicit ParamSpecBuilder(ParamSpec& spec) : spec_(spec) {}
  ParamSpecBuilder& unit(std::string unit);
  ParamSpecBuilder& defaultValue(ParamValue value);
  // No default and not required: for a value another source (an input port) may give.
  ParamSpecBuilder& optional();
  ParamSpecBuilder& atLeast(double bound);
  ParamSpecBuilder& greaterThan(double bound);
  ParamSpecBuilder& atMost(double bound);
  ParamSpecBuilder& lessThan(double bound);
  // The parameter is the scene constant `name` of the workflow's `physics:` block
  // (gravity, slope, grain_density, fluid_density, fluid_viscosity, density_ratio).
  ParamSpecBuilder& sceneConstant(std::string name);

 private:
  ParamSpec& spec_;
};

struct BEDLOAD_API ParamIssue {
  std::string param;  // the parameter the problem is reported on
  std::string message;
};

class ParamSet;
// A check across parameters of one component (e.g. d_small < d_large).
using CrossCheck = void (*)(const ParamSet&, std::vector<ParamIssue>&);

class BEDLOAD_API ParamDecl {
 public:
  ParamDecl() = default;
  explicit ParamDecl(std::string doc) : doc_(std::move(doc)) {}

  ParamSpecBuilder addBool(std::string name, std::string doc);
  ParamSpecBuilder addInt(std::string name, std::string doc);
  ParamSpecBuilder addDouble(std::string name, std::string doc);
  ParamSpecBuilder addString(std::string name, std::string doc);
  ParamSpecBuilder addChoice(std::string name, std::vector<std::string> choices, std::string doc);
  ParamSpecBuilder addVector3(std::string name, std::string doc);
  ParamSpecBuilder addDoubleList(std::string name, std::string doc);
  ParamSpecBuilder addReference(std::string name, Kind kind, std::string doc);
  void addCrossCheck(CrossCheck check) { cross_checks_.push_back(check); }
  // A parameter the type no longer has: a workflow that sets it is told `advice`.
  void retire(std::string name, std::string advice) { retired_[std::move(name)] = std::move(advice); }

  const std::string& doc() const { return doc_; }
  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;
  std::vector<std::string> names() const;
  const std::vector<CrossCheck>& crossChecks() const { return cross_checks_; }
  // The message for a key `name` the type does not declare: retired, or unknown with suggestions.
  std::string unknownKeyMessage(const std::string& name, const std::string& type_name) const;

 private:
  ParamSpecBuilder add(std::string name, ParamType type, std::string doc);

  std::string doc_;
  std::vector<ParamSpec> specs_;
  std::vector<CrossCheck> cross_checks_;
  std::map<std::string, std::string> retired_;
};

// The validated parameters of one component instance, defaults filled in and
// references resolved to the components they name.
class BEDLOAD_API ParamSet {
 public:
  void set(const std::string& name, ParamValue value);
  void setReference(const std::string& name, std::string target, std::shared_ptr<Component> component);

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  bool getBool(const std::string& name) const;
  std::int64_t getInt(const std::string& name) const;
  double getDouble(const std::string& name) const;
  const std::string& getString(const std::string& name) const;  // also choices and reference names
  const Eigen::Vector3d& getVector3(const std::string& name) const;
  const std::vector<double>& getDoubleList(const std::string& name) const;
  // The referenced component, as the interface type T (checked).
  template <class T>
  std::shared_ptr<T> reference(const std::string& name) const {
    auto component = std::dynamic_pointer_cast<T>(referencedComponent(name));
    if (!component) throw std::logic_error("parameter '" + name + "' does not reference the expected interface");
    return component;
  }

  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  const ParamValue& value(const std::string& name) const;
  std::shared_ptr<Component> referencedComponent(const std::string& name) const;

  std::map<std::string, ParamValue> values_;
  std::map<std::string, std::shared_ptr<Component>> references_;
};

}  // namespace bedload
