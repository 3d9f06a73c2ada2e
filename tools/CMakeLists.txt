find_package(CLI11 CONFIG REQUIRED)

# The programs scc and scc-offerer: option parsing and printing; the work is in the layers
# (ARCHITECTURE.md), the launching of a run in scc/launch.
add_library(scc_cli_commands STATIC Session.cpp ValidateCommand.cpp FormatCommand.cpp RunCommand.cpp
                                    GenerateCommand.cpp DeployCommand.cpp TestCommand.cpp
                                    DotCommand.cpp MonitorCommand.cpp)
target_link_libraries(scc_cli_commands PUBLIC scc_check scc_gen scc_launch scc_testing scc_dot)
target_compile_definitions(scc_cli_commands PRIVATE SCC_VERSION="${PROJECT_VERSION}")
scc_warnings(scc_cli_commands)
# scc clone and scc lint; the Clang library they use is loaded at run time (scc/usercode).
target_sources(scc_cli_commands PRIVATE CloneCommand.cpp LintCommand.cpp)
target_link_libraries(scc_cli_commands PUBLIC scc_usercode)
# mimalloc replaces malloc in the two executables (the libraries and the user's plugins then
# allocate through it too): loading 10k XML files is a malloc of every node and attribute, and
# glibc's per-thread arenas took a fifth of scc generate's instructions (bench/HISTORY.md,
# "scc generate"). Libraries and test binaries keep the system allocator, so sanitizer builds
# are not affected. It comes first on the link line, so that its malloc is found before libc's.
set(scc_allocator "")
if(SCC_WITH_MIMALLOC)
  find_package(mimalloc CONFIG REQUIRED)
  set(scc_allocator mimalloc)
endif()

add_executable(scc Main.cpp)
target_link_libraries(scc PRIVATE ${scc_allocator} scc_cli_commands CLI11::CLI11)
if(SCC_WITH_MIMALLOC)
  target_compile_definitions(scc PRIVATE SCC_WITH_MIMALLOC)
endif()
target_compile_definitions(scc PRIVATE SCC_VERSION="${PROJECT_VERSION}")
scc_warnings(scc)
install(TARGETS scc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The RemoteStateOfferer of one group (scc run starts one per group; IceGrid when deployed).
add_executable(scc-offerer OffererMain.cpp)
target_link_libraries(scc-offerer PRIVATE ${scc_allocator} scc_cli_commands CLI11::CLI11)
target_compile_definitions(scc-offerer PRIVATE SCC_VERSION="${PROJECT_VERSION}")
scc_warnings(scc-offerer)
add_dependencies(scc scc-offerer)
if(SCC_WITH_TOOLING)
  add_dependencies(scc scc_tooling)
endif()
install(TARGETS scc-offerer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Both programs in <build>/bin, as installed in <prefix>/bin: scc finds scc-offerer beside it.
set_target_properties(scc scc-offerer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
