// Running components in tests: a workflow given as text with statically
// registered types, or single nodes against a context of their own.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>

#include "bedload/core/registry.hpp"
#include "bedload/io/output_store.hpp"
#include "bedload/runtime/run_context.hpp"
#include "bedload/runtime/simulation.hpp"
#include "bedload/workflow/workflow.hpp"
#include "support/temp_files.hpp"

namespace bedload::test {

using RegisterTypes = void (*)(Registrar&);

// A finished run; the registry outlives the workflow whose types it holds.
struct WorkflowRun {
  std::unique_ptr<Registry> registry;
  Workflow workflow;
  RunResult result;

  Node& node(const std::string& component) const;
};

// Registers the built-in types and `types`, writes `text` into `dir` and runs it into dir/`out`.
WorkflowRun runWorkflowText(const TempDir& dir, const std::string& text, std::initializer_list<RegisterTypes> types,
                            const std::filesystem::path& out = "run");

// A run context writing to a fresh folder, for calling a node's methods directly.
class NodeContext {
 public:
  explicit NodeContext(double time_step = 1.0e-3);
  RunContext& get() { return context_; }

 private:
  TempDir dir_;
  OutputStore store_;
  RunContext context_;
};

}  // namespace bedload::test
