#pragma once
// A precompiled header of the headers that every file of a clone includes through its
// generated header (runtime/GeneratedState.h: the runtime, the standard library, Eigen). It is
// built once per scc clone run; each file's parse then reads their declarations from it
// instead of parsing them again, which is most of the time a parse of a small file takes.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scc::tooling {

// Precompiles `headers` (include names, as in #include <...>) with `args` into `dir`. Returns
// the .pch file, or nothing (with `error`) when they could not be compiled.
std::optional<std::filesystem::path> buildSharedPch(const std::vector<std::string>& headers,
                                                    const std::vector<std::string>& args,
                                                    const std::filesystem::path& dir,
                                                    std::string& error);

}  // namespace scc::tooling
