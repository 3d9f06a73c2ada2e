#pragma once
// Loading the plugins of the groups a run reaches: shared by scc run and scc-offerer, so that a
// group's states have the same C++ behaviour in either process.
#include <string>
#include <vector>

#include "scc/model/Group.h"
#include "scc/runtime/StateRegistry.h"

namespace scc::launch {

// Loads `plugins` (--plugin FILE), then the plugin of every group in `groups`, found on
// `pluginPaths`, SCC_PLUGIN_PATH, scc's own plugins and the group's folder. Errors and
// warnings go to stderr prefixed with `who` ("scc run"); false if a plugin cannot be loaded.
bool loadGroupPlugins(const std::string& who, const std::vector<std::string>& plugins,
                      const std::vector<std::string>& pluginPaths,
                      const std::vector<const model::Group*>& groups,
                      runtime::StateRegistry& registry);

}  // namespace scc::launch
