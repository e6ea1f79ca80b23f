#include "bedload/core/component.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

#include "bedload/core/logging.hpp"

namespace bedload {

namespace {
struct KindName {
  Kind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {{Kind::ContactLaw, "contact_law"},
                                   {Kind::DragClosure, "drag_closure"},
                                   {Kind::TurbulenceModel, "turbulence_model"},
                                   {Kind::VelocityFluctuation, "velocity_fluctuation"},
                                   {Kind::Stage, "stage"},
                                   {Kind::Averager, "averager"},
                                   {Kind::PostProcessor, "post_processor"}};
}  // namespace

std::string toString(Kind kind) {
  for (const auto& entry : kKindNames)
    if (entry.kind == kind) return entry.name;
  return "?";
}

std::optional<Kind> kindFromString(const std::string& text) {
  for (const auto& entry : kKindNames)
    if (text == entry.name) return entry.kind;
  return std::nullopt;
}

std::vector<std::string> kindNames() {
  std::vector<std::string> names;
  for (const auto& entry : kKindNames) names.emplace_back(entry.name);
  return names;
}

bool isNodeKind(Kind kind) { return kind == Kind::Stage || kind == Kind::Averager || kind == Kind::PostProcessor; }

Component::~Component() = default;

void Component::setName(std::string name) {
  name_ = std::move(name);
  logger_ = componentLogger(name_);
}

spdlog::logger& Component::log() const {
  if (!logger_) throw std::logic_error("component has no name yet");
  return *logger_;
}

PortData::~PortData() = default;

const PortSpec* Ports::findInput(const std::string& name) const {
  for (const auto& port : inputs)
    if (port.name == name) return &port;
  return nullptr;
}

const PortSpec* Ports::findOutput(const std::string& name) const {
  for (const auto& port : outputs)
    if (port.name == name) return &port;
  return nullptr;
}

std::shared_ptr<PortData> Node::output(const std::string& port) const {
  if (const auto it = outputs_.find(port); it != outputs_.end()) return it->second;
  const auto forwarded = forwards_.find(port);
  if (forwarded == forwards_.end()) return nullptr;
  const auto input = inputs_.find(forwarded->second);
  return input == inputs_.end() ? nullptr : input->second;
}

const char* toString(PortAccess access) {
  switch (access) {
    case PortAccess::Read: return "reads";
    case PortAccess::Modify: return "modifies";
    case PortAccess::Accumulate: return "adds to";
  }
  return "?";
}

void Node::connectInput(const std::string& port, std::shared_ptr<PortData> data, PortAccess access) {
  inputs_[port] = std::move(data);
  input_access_[port] = access;
}

void Node::requireWritable(const std::string& port) const {
  const auto it = input_access_.find(port);
  if (it == input_access_.end() || it->second == PortAccess::Read)
    throw std::logic_error("component '" + name() + "': input port '" + port +
                           "' is declared read-only; a node that writes its input declares the port "
                           "PortAccess::Modify or PortAccess::Accumulate");
}

PortData& Node::connectedInput(const std::string& port) const {
  const auto it = inputs_.find(port);
  if (it == inputs_.end() || !it->second)
    throw std::logic_error("component '" + name() + "': input port '" + port + "' is not connected");
  return *it->second;
}

void Node::throwPortTypeError(const std::string& port, std::string_view expected, std::string_view actual) const {
  throw std::logic_error("component '" + name() + "': input port '" + port + "' expects " + std::string(expected) +
                         " but is connected to " + std::string(actual));
}

}  // namespace bedload
