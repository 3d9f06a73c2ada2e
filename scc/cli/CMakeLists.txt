find_package(CLI11 CONFIG REQUIRED)

add_library(scc_cli_commands STATIC Session.cpp ValidateCommand.cpp FormatCommand.cpp RunCommand.cpp
                                    GenerateCommand.cpp)
target_link_libraries(scc_cli_commands PUBLIC scc_check scc_gen scc_runtime)
target_compile_definitions(scc_cli_commands PRIVATE SCC_VERSION="${PROJECT_VERSION}")
scc_warnings(scc_cli_commands)

add_executable(scc Main.cpp)
target_link_libraries(scc PRIVATE scc_cli_commands CLI11::CLI11)
target_compile_definitions(scc PRIVATE SCC_VERSION="${PROJECT_VERSION}")
scc_warnings(scc)
install(TARGETS scc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
