#pragma once
// scc generate for one group: a typed <State>GeneratedBase<T> per state, the group's
// StatechartContext, the plugin entry point, and user-code skeletons.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scc/gen/Templates.h"
#include "scc/resolve/Workspace.h"

namespace scc::gen {

struct GeneratedFile {
  std::filesystem::path path;  // relative to the output folder
  std::string contents;
};

// The generated files of `group`. User classes are registered for the states whose <State>.h
// exists in `userCodeDir`. Nullopt (with diagnostics) when a name is not usable in C++.
std::optional<std::vector<GeneratedFile>> generateGroup(const resolve::Workspace& ws,
                                                        const model::Group& group,
                                                        const std::filesystem::path& userCodeDir,
                                                        const TemplateSet& templates,
                                                        DiagnosticEngine& diags);

// <State>.h and <State>.cpp for every state of the group (paths relative to the user-code folder).
std::vector<GeneratedFile> skeletonFiles(const model::Group& group, const TemplateSet& templates);

// The files a group's generated code depends on: its .scgxml, its state files, and those of
// the groups it uses through RemoteStates.
std::vector<std::filesystem::path> generationInputs(const resolve::Workspace& ws,
                                                    const model::Group& group);

}  // namespace scc::gen
