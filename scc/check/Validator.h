#pragma once
// scc validate: the semantic rules of scc-format(5) over groups of a workspace. Each rule has a
// stable id (scc/support/Rules.def), a positive and a negative test, and a line in
// man/scc-validate.1.
#include <optional>
#include <string>
#include <vector>

#include "scc/resolve/Workspace.h"

namespace scc::check {

struct ValidateOptions {
  // Check defaults and required inputs for this profile only (default: every profile).
  std::optional<std::string> profile;
  // Only what generated code depends on (scc generate): the group's files and names, parameter
  // names and types, events; not defaults, mappings or transitions, and not the groups
  // reached through RemoteStates (their code is not generated here).
  bool generatedCodeOnly = false;
};

// Validates `groups` and every group they depend on through RemoteStates.
void validate(const resolve::Workspace& ws, const std::vector<const model::Group*>& groups,
              const ValidateOptions& options);

}  // namespace scc::check
