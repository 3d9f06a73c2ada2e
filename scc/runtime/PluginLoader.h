#pragma once
// Finds and loads group plugins (lib<Group>Plugin.so) with dlopen.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scc/runtime/StateRegistry.h"

namespace scc::runtime {

// The plugin file name of a group: "lib<Group>Plugin.so".
std::string pluginFileName(const std::string& group);

// Folders searched for plugins, in order: `extra` (--plugin-path), SCC_PLUGIN_PATH, then the
// plugins scc ships (<prefix>/lib/scc/plugins, or the build tree's).
std::vector<std::filesystem::path> pluginSearchPath(
    const std::vector<std::filesystem::path>& extra);

// The plugin of `group`, looked up in `searchPath` only. Never in the group's own folder: a
// package from elsewhere must not run code (a library's constructors run at dlopen) because a
// lib<Group>Plugin.so lies beside its group file; its folder must be named with --plugin-path.
std::optional<std::filesystem::path> findPlugin(
    const std::string& group, const std::vector<std::filesystem::path>& searchPath);

// Loads a plugin and lets it register its state classes; on failure sets `error`. Loaded
// libraries stay loaded for the life of the process.
bool loadPlugin(const std::filesystem::path& path, StateRegistry& registry, std::string& error);

}  // namespace scc::runtime
