#pragma once
// Runs statecharts from XML packages inside a test: loads the package path (the test's data
// packages, the examples, scc's own packages), checks that it validates, compiles a Program
// with the test's own user classes, and runs it.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "scc/check/Validator.h"
#include "scc/launch/ProgramBuilder.h"
#include "scc/resolve/Workspace.h"
#include "scc/runtime/StateRegistry.h"
#include "scc/runtime/Statechart.h"
#include "scc/support/DiagnosticPrinter.h"
#include "scc/support/Paths.h"

namespace scc::test {

inline std::filesystem::path runtimeData(const std::string& package) {
  return std::filesystem::path(SCC_RUNTIME_TEST_DATA) / package;
}
inline std::filesystem::path example(const std::string& package) {
  return std::filesystem::path(SCC_EXAMPLES_DIR) / package;
}

// Charts are created on the heap in these tests: ThreadSanitizer forgets a mutex when its heap
// memory is freed, but not when a stack frame is reused, and std::mutex does not tell it; two
// charts at the same stack address would look like one chart with inverted lock orders.
class RuntimeHarness {
 public:
  explicit RuntimeHarness(const std::vector<std::filesystem::path>& roots) {
    for (const auto& r : roots)
      ws.addSearchRoot(r);
    for (const auto& r : defaultPackagePath())
      ws.addSearchRoot(r);
    ws.load();
  }

  // The group, validated with no errors (the test fails otherwise).
  const model::Group& group(const std::string& name) {
    const model::Group* g = ws.findGroup(name);
    if (g == nullptr) throw std::runtime_error("no group " + name);
    check::validate(ws, {g}, {});
    if (diags.hasErrors()) {
      std::ostringstream out;
      printText(out, diags, TextOptions{false, false, true});
      ADD_FAILURE() << "the test chart does not validate:\n" << out.str();
    }
    return *g;
  }

  std::shared_ptr<runtime::Program> program(const std::string& groupName, const std::string& state,
                                            const std::string& profile = "Root") {
    launch::BuildOptions options;
    options.profile = profile;
    options.registry = &registry;
    auto p = launch::buildProgram(ws, group(groupName), state, options);
    if (!p) throw std::runtime_error(p.error().message);
    return *p;
  }

  // Runs to the end (or the timeout) and returns the result.
  runtime::RunResult run(const std::string& groupName, const std::string& state,
                         const std::vector<std::pair<std::string, runtime::Value>>& inputs = {},
                         std::chrono::milliseconds timeout = std::chrono::seconds(20),
                         const std::string& profile = "Root") {
    auto chartOwner = std::make_unique<runtime::Statechart>(program(groupName, state, profile));
    runtime::Statechart& chart = *chartOwner;
    chart.start(inputs);
    return chart.wait(timeout);
  }

  SourceManager sources;
  DiagnosticEngine diags{sources};
  resolve::Workspace ws{sources, diags};
  runtime::StateRegistry registry;
};

inline const runtime::Value* output(const runtime::RunResult& r, const std::string& name) {
  for (const auto& [n, v] : r.outputs) {
    if (n == name) return &v;
  }
  return nullptr;
}

}  // namespace scc::test
