#include "support/runs.hpp"

namespace bedload::test {

Node& WorkflowRun::node(const std::string& component) const {
  return dynamic_cast<Node&>(*workflow.find(component)->object);
}

WorkflowRun runWorkflowText(const TempDir& dir, const std::string& text, std::initializer_list<RegisterTypes> types,
                            const std::filesystem::path& out) {
  WorkflowRun run{std::make_unique<Registry>(), {}, {}};
  registerBuiltinTypes(*run.registry);
  for (const RegisterTypes add : types) add(*run.registry);
  run.workflow = loadWorkflow(dir.write("workflow.yaml", text), {}, *run.registry);
  RunOptions options;
  options.out_dir = dir.path() / out;
  run.result = runWorkflow(run.workflow, options);
  return run;
}

NodeContext::NodeContext(double time_step)
    : store_(dir_.path() / "out.h5"), context_(time_step, 0, 1, dir_.path(), store_) {}

}  // namespace bedload::test
