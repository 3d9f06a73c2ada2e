#pragma once
// Loads scc's Clang libtooling library on first use (see scc/tooling/Tooling.h for why it is
// not linked): SCC_TOOLING_LIBRARY if set, else <prefix>/<libdir>/scc/libscc_tooling.so of an
// installed scc, else the one in the build tree.
#include <string>

#include "scc/tooling/Tooling.h"

namespace scc::usercode {

// Null, with `error` saying why, when the library cannot be loaded. Loaded once per process.
tooling::Tooling* loadTooling(std::string& error);

}  // namespace scc::usercode
