#pragma once
// Which .cpp files of a group may be parsed together in one translation unit (a generated
// source that #includes them one after another) without changing what any of them means, so
// that the group's generated headers are parsed once instead of once per file. Decided from
// the files' tokens alone (Clang's raw lexer, no preprocessing), conservatively: a file that
// could change the meaning of the files after it, or that a group header it includes could, is
// parsed on its own. See the .cpp for the rule.
#include <filesystem>
#include <vector>

#include "scc/tooling/RenameRules.h"

namespace scc::tooling {

// A C++ header by its extension (.h, .hh, .hpp, .hxx).
inline bool isHeaderFile(const std::filesystem::path& p) {
  const std::filesystem::path e = p.extension();
  return e == ".h" || e == ".hh" || e == ".hpp" || e == ".hxx";
}

// One flag per file of `files` (a group's C++ files): true for a .cpp that may share the
// group's translation unit; always false for a header.
std::vector<bool> filesThatMayShareUnit(const std::vector<std::filesystem::path>& files,
                                        const RenameRules& rules);

}  // namespace scc::tooling
