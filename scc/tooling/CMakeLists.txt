# libscc_tooling.so: scc's use of Clang libtooling (clone's C++ rewriting, lint). A module that
# scc loads with dlopen only when a command needs it; nothing links it, the runtime least of all.
# LLVM accepts a request for its major.minor only (19.1), not for 19.
find_package(LLVM 19.1 CONFIG REQUIRED HINTS /usr/lib/llvm-19/lib/cmake/llvm)
find_package(Clang 19.1 CONFIG REQUIRED HINTS /usr/lib/llvm-19/lib/cmake/clang)

add_library(scc_tooling MODULE ToolingEntry.cpp ClangRunner.cpp GroupRenamer.cpp RenameRules.cpp
                               LintChecks.cpp RewriteRun.cpp SharedPch.cpp SharedUnitScan.cpp)
target_include_directories(scc_tooling SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
target_link_libraries(scc_tooling PRIVATE scc_support clang-cpp LLVM Threads::Threads)
# Clang needs its own builtin headers (stddef.h, ...) whatever compiler the flags came from.
target_compile_definitions(scc_tooling PRIVATE
  SCC_CLANG_RESOURCE_DIR="${LLVM_LIBRARY_DIR}/clang/${LLVM_VERSION_MAJOR}")
# Installed in <libdir>/scc/, beside the other scc libraries' folder.
set_target_properties(scc_tooling PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN/..")
scc_warnings(scc_tooling)
# GCC 12 reports -Wnonnull in Clang's own inline code (ExternalASTSource.h, LazyOffsetPtr) once
# it is inlined into ours; the warning is about LLVM's header, not about scc's code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(scc_tooling PRIVATE -Wno-nonnull)
endif()
install(TARGETS scc_tooling LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/scc)
