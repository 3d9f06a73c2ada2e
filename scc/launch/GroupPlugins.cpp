#include "scc/launch/GroupPlugins.h"

#include <filesystem>
#include <iostream>
#include <set>

#include "scc/runtime/PluginLoader.h"

namespace scc::launch {
namespace fs = std::filesystem;

namespace {
bool hasUserCode(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".cpp") return true;
  }
  return false;
}
}  // namespace

bool loadGroupPlugins(const std::string& who, const std::vector<std::string>& plugins,
                      const std::vector<std::string>& pluginPaths,
                      const std::vector<const model::Group*>& groups,
                      runtime::StateRegistry& registry) {
  std::set<fs::path> loaded;
  for (const std::string& p : plugins) {
    std::string error;
    if (!runtime::loadPlugin(p, registry, error)) {
      std::cerr << who << ": cannot load plugin '" << p << "': " << error << '\n';
      return false;
    }
    loaded.insert(fs::weakly_canonical(p));
  }
  std::vector<fs::path> extra(pluginPaths.begin(), pluginPaths.end());
  auto searchPath = runtime::pluginSearchPath(extra);
  for (const model::Group* g : groups) {
    auto found = runtime::findPlugin(g->name, searchPath);
    if (!found) {
      std::error_code ec;
      bool beside = fs::is_regular_file(g->dir / runtime::pluginFileName(g->name), ec);
      if ((beside || hasUserCode(g->dir)) && !registry.hasGroup(g->name)) {
        std::cerr << who << ": warning: group '" << g->name << "' has C++ user code but no plugin "
                  << runtime::pluginFileName(g->name)
                  << " was found (searched --plugin-path, SCC_PLUGIN_PATH "
                  << "and scc's plugins); its states run with empty phases\n";
        if (beside) {
          std::cerr
              << who << ": note: " << (g->dir / runtime::pluginFileName(g->name)).string()
              << " lies beside the group file but is not loaded: code in a package runs only from "
                 "a folder you name with --plugin-path\n";
        }
      }
      continue;
    }
    std::error_code ec;
    if (!loaded.insert(fs::weakly_canonical(*found, ec)).second) continue;
    std::string error;
    if (!runtime::loadPlugin(*found, registry, error)) {
      std::cerr << who << ": cannot load plugin '" << found->string() << "' of group '" << g->name
                << "': " << error << '\n';
      return false;
    }
  }
  return true;
}

}  // namespace scc::launch
