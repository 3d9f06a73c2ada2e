#include "scc/usercode/ToolingLoader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "scc/support/Paths.h"

namespace scc::usercode {
namespace fs = std::filesystem;

namespace {

fs::path libraryPath() {
  if (const char* env = std::getenv("SCC_TOOLING_LIBRARY")) return env;
  std::error_code ec;
  fs::path installed = executableDir() / ".." / SCC_INSTALL_LIBDIR / "scc" / "libscc_tooling.so";
  if (fs::exists(installed, ec)) return installed;
  return SCC_TOOLING_BUILD_PATH;
}

}  // namespace

tooling::Tooling* loadTooling(std::string& error) {
  static std::unique_ptr<tooling::Tooling> loaded;
  static std::string loadError;
  static bool tried = false;
  if (!tried) {
    tried = true;
    fs::path path = libraryPath();
    // Never unloaded: Clang's static state must outlive every object it made.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      loadError =
          "cannot load '" + path.string() + "': " + (why != nullptr ? why : "unknown error");
    } else if (auto create = reinterpret_cast<tooling::Tooling* (*)()>(
                   ::dlsym(handle, "scc_tooling_create"))) {
      loaded.reset(create());
    } else {
      loadError = "'" + path.string() + "' has no scc_tooling_create";
    }
  }
  error = loadError;
  return loaded.get();
}

}  // namespace scc::usercode
