# Distributed statecharts over Ice: remote round trip vs a raw Ice twoway, kill -9 to
# Failure, and the same chart in one process. Run by hand: scc_remote_bench [ROUNDS] [KILLS].
add_executable(scc_remote_bench RemoteBench.cpp)
target_link_libraries(scc_remote_bench PRIVATE scc_launch)
target_compile_definitions(scc_remote_bench PRIVATE SCC_ICE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/ice/data"
                                                    SCC_OFFERER="$<TARGET_FILE:scc-offerer>"
                                                    SCC_ICE_TEST_PLUGIN="$<TARGET_FILE:IceTestPlugin>")
scc_warnings(scc_remote_bench)
add_dependencies(scc_remote_bench scc-offerer IceTestPlugin)
