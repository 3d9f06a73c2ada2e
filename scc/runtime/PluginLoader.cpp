#include "scc/runtime/PluginLoader.h"

#include <dlfcn.h>

#include <cstdlib>

#include "scc/runtime/Plugin.h"
#include "scc/support/Paths.h"

namespace scc::runtime {
namespace fs = std::filesystem;

std::string pluginFileName(const std::string& group) {
  return "lib" + group + "Plugin.so";
}

std::vector<fs::path> pluginSearchPath(const std::vector<fs::path>& extra) {
  std::vector<fs::path> out = extra;
  for (const auto& p : splitPathList(std::getenv("SCC_PLUGIN_PATH")))
    out.push_back(p);
  std::error_code ec;
  fs::path installed = executableDir() / ".." / SCC_INSTALL_PLUGIN_DIR;
  if (fs::is_directory(installed, ec)) {
    out.push_back(fs::weakly_canonical(installed, ec));
  } else {
    out.emplace_back(SCC_BUILD_PLUGIN_DIR);  // scc runs from its build tree
  }
  return out;
}

std::optional<fs::path> findPlugin(const std::string& group,
                                   const std::vector<fs::path>& searchPath) {
  std::error_code ec;
  std::string name = pluginFileName(group);
  for (const fs::path& dir : searchPath) {
    if (fs::is_regular_file(dir / name, ec)) return dir / name;
  }
  return std::nullopt;
}

bool loadPlugin(const fs::path& path, StateRegistry& registry, std::string& error) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    error = why != nullptr ? why : "dlopen failed";
    return false;
  }
  using AbiFn = int (*)();
  using RegisterFn = void (*)(StateRegistry&);
  auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "scc_plugin_abi_version"));
  auto reg = reinterpret_cast<RegisterFn>(dlsym(handle, "scc_plugin_register"));
  if (abi == nullptr || reg == nullptr) {
    error = "not an scc plugin (no SCC_STATECHART_PLUGIN entry point)";
    dlclose(handle);
    return false;
  }
  if (abi() != SCC_PLUGIN_ABI_VERSION) {
    error = "built for plugin ABI " + std::to_string(abi()) + ", this scc has " +
            std::to_string(SCC_PLUGIN_ABI_VERSION) + "; rebuild the plugin";
    dlclose(handle);
    return false;
  }
  reg(registry);
  return true;
}

}  // namespace scc::runtime
