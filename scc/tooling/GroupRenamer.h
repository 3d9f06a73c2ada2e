#pragma once
// The Clang action that finds where a group's user code uses the names that change in its
// clone (RenameRules): declarations and references of the group's namespace and of names
// that begin with the group's name, using-directives and namespace aliases, the namespace's
// closing comment, #include paths, and string literals that are exactly such a name. Each
// becomes an edit of the token's spelling; text that merely contains a name is not touched.
// Only the declarations written in `files` are visited, not the headers they include (the
// runtime, the standard library, Eigen), which cannot hold an edit.
#include <clang/Frontend/FrontendAction.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>

#include "scc/tooling/RenameRules.h"

namespace scc::tooling {

struct Edit {
  unsigned offset = 0;
  unsigned length = 0;
  std::string text;
  auto operator<=>(const Edit&) const = default;
};

struct RenameResult {
  std::shared_ptr<const std::set<std::string>> files;  // only edits in these (real paths) are kept
  std::map<std::string, std::set<Edit>> edits;         // by real path
  std::set<std::string> entered;  // the files of `files` that the parse read (a .cpp's headers)
  std::set<std::tuple<std::string, unsigned, std::string>> inMacros;  // path, offset, name
};

std::unique_ptr<clang::FrontendAction> makeRenameAction(const RenameRules& rules,
                                                        RenameResult& result);

}  // namespace scc::tooling
