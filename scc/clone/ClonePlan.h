#pragma once
// What `scc clone --prefix P GROUP...` does to each group (paper 4.4, figure 8): the groups
// reached from GROUP through RemoteStates, recursively, are cloned as <P><Group>, except those
// whose clone exists already on the package path (reused: the new clones point at it), and
// those that stay as they are (left: shipped with scc, --keep, or not on the package path).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/resolve/Workspace.h"

namespace scc::clone {

enum class Action { Clone, Reuse, Leave };

struct PlannedGroup {
  std::string name;                     // the original group's name
  const model::Group* group = nullptr;  // the original; null when not on the package path
  Action action = Action::Leave;
  std::string newName;                     // <prefix><name>, for Clone and Reuse
  const model::Group* existing = nullptr;  // Reuse: the clone found on the package path
  std::string reason;                      // Leave: why ("ships with scc", ...)
  std::vector<std::string> usedBy;         // the groups that reach it (empty for GROUP arguments)
};

struct PlanOptions {
  std::string prefix;
  std::vector<std::string> keep;                    // --keep GROUP: left, and not followed
  std::vector<std::filesystem::path> shippedRoots;  // groups under these folders are left
};

struct ClonePlan {
  std::string prefix;
  std::vector<PlannedGroup> groups;  // breadth-first from the roots, each group once

  [[nodiscard]] const PlannedGroup* find(std::string_view originalName) const;
  // The name a reference to `originalName` gets in the clones: <prefix><name> for cloned and
  // reused groups, nullopt for the others (their references stay as they are).
  [[nodiscard]] std::optional<std::string> renamed(std::string_view originalName) const;
  [[nodiscard]] std::size_t count(Action action) const;
};

// True for a prefix that can start a C++ identifier and a file name: [A-Za-z_][A-Za-z0-9_]*.
bool isValidPrefix(std::string_view prefix);

ClonePlan planClone(const resolve::Workspace& ws, const std::vector<const model::Group*>& roots,
                    const PlanOptions& options);

}  // namespace scc::clone
