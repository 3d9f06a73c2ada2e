#pragma once
// scc validate: the semantic rules of FORMAT.md over groups of a workspace. Each rule has a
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
};

// Validates `groups` and every group they depend on through RemoteStates.
void validate(const resolve::Workspace& ws, const std::vector<const model::Group*>& groups,
              const ValidateOptions& options);

}  // namespace scc::check
