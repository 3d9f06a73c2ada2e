find_package(CLI11 CONFIG REQUIRED)

add_library(scc_cli_commands STATIC Session.cpp ValidateCommand.cpp FormatCommand.cpp RunCommand.cpp
                                    GenerateCommand.cpp GroupPlugins.cpp DistributedRun.cpp)
target_link_libraries(scc_cli_commands PUBLIC scc_check scc_gen scc_runtime scc_runtime_ice)
target_compile_definitions(scc_cli_commands PRIVATE SCC_VERSION="${PROJECT_VERSION}")
scc_warnings(scc_cli_commands)

add_executable(scc Main.cpp)
target_link_libraries(scc PRIVATE scc_cli_commands CLI11::CLI11)
target_compile_definitions(scc PRIVATE SCC_VERSION="${PROJECT_VERSION}")
scc_warnings(scc)
install(TARGETS scc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The RemoteStateOfferer of one group (scc run starts one per group; IceGrid when deployed).
add_executable(scc-offerer OffererMain.cpp)
target_link_libraries(scc-offerer PRIVATE scc_cli_commands)
target_compile_definitions(scc-offerer PRIVATE SCC_VERSION="${PROJECT_VERSION}")
scc_warnings(scc-offerer)
add_dependencies(scc scc-offerer)
install(TARGETS scc-offerer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
