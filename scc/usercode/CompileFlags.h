#pragma once
// The compiler flags under which a group's user code compiles, as scc_add_statechart_group
// builds it: its generated headers (written by this to a temporary folder), the user-code
// folder, scc's runtime headers and Eigen. For clone and lint, which parse the user code.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scc/resolve/Workspace.h"

namespace scc::usercode {

// The flags that find scc's runtime headers and Eigen, a part of every group's flags.
std::vector<std::string> sharedCompileFlags();

// The header that every generated header includes (templates/*.generated.h.mustache), so
// that all user code includes it: what clone precompiles once for all files.
inline constexpr const char* kSharedHeader = "scc/runtime/GeneratedState.h";

// Generates the group's headers under `scratch` and returns the flags (absolute paths only);
// nullopt (reported in `ws`'s diagnostics) when the group cannot be generated.
std::optional<std::vector<std::string>> groupCompileFlags(const resolve::Workspace& ws,
                                                          const model::Group& group,
                                                          const std::filesystem::path& scratch);

}  // namespace scc::usercode
