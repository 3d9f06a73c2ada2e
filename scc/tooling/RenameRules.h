#pragma once
// Which names of a group's user code change when the group is cloned, decided on names alone
// (GroupRenamer finds where the code uses them): the group's namespace, names that begin with
// a group's name (HandGroupRemoteStateOfferer), include paths of renamed files and folders,
// and string literals that are exactly a group's or its offerer's name (registration names).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/tooling/Tooling.h"

namespace scc::tooling {

class RenameRules {
 public:
  RenameRules(std::vector<GroupRename> renames, std::map<std::string, std::string> renamedFiles)
      : renames_(std::move(renames)), files_(std::move(renamedFiles)) {}

  // A top-level namespace named after a renamed group.
  [[nodiscard]] std::optional<std::string> namespaceName(std::string_view name) const;
  // An identifier that begins with a renamed group's name and goes on with an upper-case
  // letter or '_' (HandGroupRemoteStateOfferer, not HandGroupie).
  [[nodiscard]] std::optional<std::string> prefixedName(std::string_view name) const;
  // "HandGroup/HandGroupRemoteStateOfferer.h" -> "ICubHandGroup/ICubHandGroupRemoteStateOfferer.h".
  [[nodiscard]] std::optional<std::string> includePath(std::string_view path) const;
  // "HandGroup" or "HandGroupRemoteStateOfferer" exactly; a longer text stays.
  [[nodiscard]] std::optional<std::string> stringLiteral(std::string_view text) const;

 private:
  std::vector<GroupRename> renames_;
  std::map<std::string, std::string> files_;
};

}  // namespace scc::tooling
