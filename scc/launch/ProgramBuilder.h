#pragma once
// Compiles the resolved model of one top state (and every state it reaches, across groups)
// into a Program for the active profile.
#include <memory>
#include <string>
#include <string_view>

#include "scc/resolve/Workspace.h"
#include "scc/runtime/Program.h"
#include "scc/runtime/StateRegistry.h"
#include "scc/support/Expected.h"

namespace scc::launch {

struct BuildOptions {
  std::string profile = "Root";
  const runtime::StateRegistry* registry =
      nullptr;  // user classes; null: every state has empty phases
};

Expected<std::shared_ptr<runtime::Program>> buildProgram(const resolve::Workspace& ws,
                                                         const model::Group& group,
                                                         std::string_view topState,
                                                         const BuildOptions& options);

// "key = value" lines of Configuration text (comments and blank lines skipped), merged for the
// profile's lineage: Root first, the profile itself last.
std::unordered_map<std::string, std::string> mergedProperties(
    const model::Group& group, const std::vector<std::string>& lineage);

}  // namespace scc::launch
