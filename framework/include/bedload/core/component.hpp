// Components: the two roles of a workflow's building blocks.
//  - Closures (contact_law, drag_closure, turbulence_model, velocity_fluctuation) are models called
//    from inner loops; a node holds one through a reference parameter.
//  - Nodes (stage, averager, post_processor) are scheduled in the workflow
//    graph and exchange data through typed ports.
#pragma once

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bedload/core/export.hpp"

namespace spdlog {
class logger;
}

namespace bedload {

enum class Kind { ContactLaw, DragClosure, TurbulenceModel, VelocityFluctuation, Stage, Averager, PostProcessor };

BEDLOAD_API std::string toString(Kind kind);
BEDLOAD_API std::optional<Kind> kindFromString(const std::string& text);
BEDLOAD_API std::vector<std::string> kindNames();
BEDLOAD_API bool isNodeKind(Kind kind);

class BEDLOAD_API Component {
 public:
  virtual ~Component();
  Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  void setName(std::string name);
  // The component's named logger ("bedload.<name>"), writing to the terminal and run.log.
  spdlog::logger& log() const;

 private:
  std::string name_;
  std::shared_ptr<spdlog::logger> logger_;
};

class BEDLOAD_API Closure : public Component {};

// Data exchanged through ports. Each concrete type names itself with a static
// `type_name`, which is the port type checked by the graph.
class StateWriter;
class StateReader;

class BEDLOAD_API PortData {
 public:
  virtual ~PortData();
  virtual std::string_view typeName() const = 0;
  // Checkpoint: the values later steps depend on (none for data set up before the run).
  virtual void saveState(const StateWriter&) const {}
  virtual void restoreState(const StateReader&) {}
};

// What a node does with the data of an input port:
//  Read        only reads it (Node::input gives a const reference);
//  Modify      changes it in place and passes it on (the DEM moving the particles);
//  Accumulate  adds to it; the data's owner consumes and clears what was added
//              (fluid forces add to the particles' external force, which the DEM
//              clears after each step, so a second force stage adds to the first).
enum class PortAccess { Read, Modify, Accumulate };
BEDLOAD_API const char* toString(PortAccess access);

struct BEDLOAD_API PortSpec {
  std::string name;
  std::string data_type;
  std::string doc;
  bool optional = false;  // an input the node can run without
  PortAccess access = PortAccess::Read;
};

struct BEDLOAD_API Ports {
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;

  template <class T>
  Ports& input(std::string name, std::string doc, PortAccess access = PortAccess::Read) {
    inputs.push_back({std::move(name), std::string(T::type_name), std::move(doc), false, access});
    return *this;
  }
  // An input the node can run without (it checks Node::hasInput).
  template <class T>
  Ports& optionalInput(std::string name, std::string doc, PortAccess access = PortAccess::Read) {
    inputs.push_back({std::move(name), std::string(T::type_name), std::move(doc), true, access});
    return *this;
  }
  template <class T>
  Ports& output(std::string name, std::string doc) {
    outputs.push_back({std::move(name), std::string(T::type_name), std::move(doc)});
    return *this;
  }
  const PortSpec* findInput(const std::string& name) const;
  const PortSpec* findOutput(const std::string& name) const;
};

class RunContext;

// Stability of an explicit integration inside a node, for the node's own step.
struct BEDLOAD_API TimeStepLimit {
  double stable = std::numeric_limits<double>::infinity();       // refuse steps above this
  double recommended = std::numeric_limits<double>::infinity();  // used by `time_step: auto`
  std::string reason;                                            // what sets the limit
};

// What a node will allocate, known once it is connected (before initialize):
// the figures of the scene-size guard of `check` and `run`. Real numbers, so
// that a mistyped box of 1e9 grains per side does not overflow.
struct PlannedSize {
  double particles = 0.0;
  double fluid_cells = 0.0;
};

class BEDLOAD_API Node : public Component {
 public:
  // Called once, in graph order, before the first step; inputs are connected.
  virtual void initialize(RunContext&) {}
  // Called once after all inputs are wired, before the time step is resolved:
  // the place to read the scene from inputs and check it. Throw
  // std::invalid_argument with the reason to refuse the workflow (reported
  // as invalid input at the component).
  virtual void connected() {}
  // One scheduled call, covering `RunContext::nodeTimeStep()` of simulated time up to `callEnd()`.
  virtual void execute(RunContext& context) = 0;
  // Called once after the last step (also when the run stops early).
  virtual void finalize(RunContext&) {}
  virtual TimeStepLimit timeStepLimit() const { return {}; }
  // Number of particles the node moves (for particle-steps per second).
  virtual std::size_t particleCount() const { return 0; }
  // The particles and fluid cells the node's outputs will hold (see PlannedSize).
  virtual PlannedSize plannedSize() const { return {}; }
  // Checkpoint: what later steps depend on that `initialize` does not rebuild
  // (running sums, sample clocks, the DEM's contacts). A restart initialises
  // every node as usual, restores the data of the ports, then the nodes in
  // graph order; `restoreState` may rewrite the node's outputs up to the
  // checkpoint (the series writer does). The data a node provides through its
  // ports is saved with the data, not here.
  virtual void saveState(const StateWriter&) const {}
  virtual void restoreState(const StateReader&, RunContext&) {}
  // The data this node provides (not the inputs it forwards).
  const std::map<std::string, std::shared_ptr<PortData>>& providedOutputs() const { return outputs_; }

  std::shared_ptr<PortData> output(const std::string& port) const;
  // `access`: what the node declared for the port (the runtime passes the declaration).
  void connectInput(const std::string& port, std::shared_ptr<PortData> data, PortAccess access = PortAccess::Read);

 protected:
  template <class T, class... Args>
  std::shared_ptr<T> provide(const std::string& port, Args&&... args) {
    auto data = std::make_shared<T>(std::forward<Args>(args)...);
    outputs_[port] = data;
    return data;
  }
  bool hasInput(const std::string& port) const { return inputs_.count(port) != 0; }
  // Passes the data connected to `input` on as `output` (a stage that updates
  // its input in place, such as the DEM moving the particles it is given).
  void forward(const std::string& input, const std::string& output) { forwards_[output] = input; }
  // The data of an input port, read-only.
  template <class T>
  const T& input(const std::string& port) const {
    return typedInput<T>(port);
  }
  // The data of a port declared Modify or Accumulate, to write; a read-only port throws.
  template <class T>
  T& writableInput(const std::string& port) const {
    requireWritable(port);
    return typedInput<T>(port);
  }

 private:
  template <class T>
  T& typedInput(const std::string& port) const {
    PortData& data = connectedInput(port);
    if (data.typeName() != T::type_name) throwPortTypeError(port, T::type_name, data.typeName());
    return static_cast<T&>(data);
  }
  void requireWritable(const std::string& port) const;
  PortData& connectedInput(const std::string& port) const;
  [[noreturn]] void throwPortTypeError(const std::string& port, std::string_view expected,
                                       std::string_view actual) const;

  std::map<std::string, std::shared_ptr<PortData>> outputs_;
  std::map<std::string, std::shared_ptr<PortData>> inputs_;
  std::map<std::string, PortAccess> input_access_;
  std::map<std::string, std::string> forwards_;  // output port -> input port
};

}  // namespace bedload
