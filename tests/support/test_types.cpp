#include "support/test_types.hpp"

#include <limits>

#include "bedload/data/particles.hpp"
#include "bedload/data/time_series.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::test {

namespace {

class OtherData : public PortData {
 public:
  static constexpr std::string_view type_name = "other_data";
  std::string_view typeName() const override { return type_name; }
};

// Appends (t, calls, span, end) at each call: the call's start, the calls so
// far, the simulated time it covers and where that ends; `stable_step` tests a
// stable-step check.
class Counter : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "counter";
  static ParamDecl validParams() {
    ParamDecl decl("counts its calls");
    decl.addDouble("stable_step", "largest stable base step").unit("s").defaultValue(1.0).greaterThan(0.0);
    decl.addInt("start", "first value").defaultValue(std::int64_t{0});
    decl.addChoice("mode", {"up", "down"}, "direction").defaultValue(std::string("up"));
    decl.addVector3("direction", "a vector").unit("1").defaultValue(Eigen::Vector3d(1, 0, 0));
    decl.addDoubleList("levels", "a list").unit("m").defaultValue(std::vector<double>{}).atLeast(0.0);
    decl.addBool("verbose", "a flag").defaultValue(false);
    return decl;
  }
  static Ports ports() { return Ports().output<TimeSeries>("count", "calls so far"); }
  explicit Counter(const ParamSet& params)
      : stable_(params.getDouble("stable_step")), value_(static_cast<double>(params.getInt("start"))),
        sign_(params.getString("mode") == "up" ? 1.0 : -1.0) {
    series_ = provide<TimeSeries>("count");
    series_->addColumn("t", "s");
    series_->addColumn("count", "1");
    series_->addColumn("span", "s");
    series_->addColumn("end", "s");
  }
  void execute(RunContext& context) override {
    value_ += sign_;
    series_->appendRow({context.time(), value_, context.nodeTimeStep(), context.callEnd()});
  }
  TimeStepLimit timeStepLimit() const override { return {stable_, stable_ / 10.0, "test limit"}; }

 private:
  double stable_, value_, sign_;
  std::shared_ptr<TimeSeries> series_;
};

class Relay : public Node {
 public:
  static constexpr Kind kind = Kind::Averager;
  static constexpr const char* type_name = "relay";
  static ParamDecl validParams() { return ParamDecl("passes a series on"); }
  static Ports ports() {
    return Ports().input<TimeSeries>("in", "series in").output<TimeSeries>("out", "series out");
  }
  explicit Relay(const ParamSet&) { provide<TimeSeries>("out"); }
  void execute(RunContext&) override {}
};

class OtherSource : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "other_source";
  static ParamDecl validParams() { return ParamDecl("gives another port type"); }
  static Ports ports() { return Ports().output<OtherData>("data", "not a series"); }
  explicit OtherSource(const ParamSet&) { provide<OtherData>("data"); }
  void execute(RunContext&) override {}
};

// Breaks one particle at one step, for the failure-detection tests: a NaN
// velocity, a jump far above the bed, or a speed that crosses a diameter in a
// step; or asks for 4 EiB at that step (out_of_memory), which no machine gives.
class FaultInjector : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "fault_injector";
  static ParamDecl validParams() {
    ParamDecl decl("sets one particle's state to a fault at one step");
    decl.addInt("step", "the step to break").defaultValue(std::int64_t{10}).atLeast(0.0);
    decl.addInt("particle", "index of the particle").defaultValue(std::int64_t{0}).atLeast(0.0);
    decl.addChoice("fault", {"nan_velocity", "escape", "too_fast", "out_of_memory"}, "what to do").defaultValue(std::string("nan_velocity"));
    return decl;
  }
  static Ports ports() {
    return Ports().input<Particles>("particles", "the spheres, one of them broken", PortAccess::Modify);
  }
  explicit FaultInjector(const ParamSet& params)
      : step_(params.getInt("step")), particle_(params.getInt("particle")), fault_(params.getString("fault")) {}
  void execute(RunContext& context) override {
    if (context.step() != step_) return;
    auto& p = writableInput<Particles>("particles");
    const auto i = static_cast<Eigen::Index>(particle_);
    if (fault_ == "nan_velocity") p.velocity(0, i) = std::numeric_limits<double>::quiet_NaN();
    if (fault_ == "escape") p.position(2, i) += 10.0;
    if (fault_ == "too_fast") p.velocity(2, i) = 1.0e3;
    if (fault_ == "out_of_memory") std::vector<char>().reserve(std::size_t{1} << 62);
  }

 private:
  std::int64_t step_, particle_;
  std::string fault_;
};

// Adds a constant force to every mobile sphere's external force (an accumulating port).
class ConstantForce : public Node {
 public:
  static constexpr Kind kind = Kind::Stage;
  static constexpr const char* type_name = "constant_force";
  static ParamDecl validParams() {
    ParamDecl decl("adds a constant force to each sphere");
    decl.addVector3("force", "the force added").unit("N");
    return decl;
  }
  static Ports ports() {
    return Ports().input<Particles>("particles", "the spheres, whose external force it adds to", PortAccess::Accumulate);
  }
  explicit ConstantForce(const ParamSet& params) : force_(params.getVector3("force")) {}
  void execute(RunContext&) override {
    auto& p = writableInput<Particles>("particles");
    p.external_force.colwise() += force_;
  }

 private:
  Eigen::Vector3d force_;
};

}  // namespace

void registerTestNodes(Registrar& registrar) {
  registerType<Counter>(registrar);
  registerType<Relay>(registrar);
  registerType<OtherSource>(registrar);
  registerType<FaultInjector>(registrar);
  registerType<ConstantForce>(registrar);
}

Registry testRegistry() {
  Registry registry;
  registerBuiltinTypes(registry);
  registerTestNodes(registry);
  return registry;
}

}  // namespace bedload::test
