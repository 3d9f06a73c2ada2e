# Simulation benchmarks: real-time factor of the ARMAR-like robot and the cost of
# installed literals. Run by hand: scc_sim_bench [ROUNDS] (figures in bench/README.md).
add_executable(scc_sim_bench SimBench.cpp)
target_link_libraries(scc_sim_bench PRIVATE scc_sim_units)
target_compile_definitions(scc_sim_bench PRIVATE SCC_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/examples/robots")
scc_warnings(scc_sim_bench)
