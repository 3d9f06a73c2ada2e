#pragma once
// How statechart names and types appear in generated C++.
#include <string>
#include <string_view>

#include "scc/model/Type.h"

namespace scc::gen {

// A valid C++ identifier that is not a keyword.
bool isCppIdentifier(std::string_view name);
// The C++ type of a parameter type, fully qualified ("std::map<std::string, float>").
std::string cppType(const model::Type& type);
// "::scc::runtime::..." types need runtime/Types.h; Eigen types need Eigen (both included).

}  // namespace scc::gen
