find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)
add_executable(scc_runtime_bench TransitionBench.cpp AllocationCounter.cpp)
target_link_libraries(scc_runtime_bench PRIVATE scc_launch benchmark::benchmark Boost::headers)
target_compile_definitions(scc_runtime_bench PRIVATE SCC_BENCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
scc_warnings(scc_runtime_bench)
target_compile_options(scc_runtime_bench PRIVATE -Wno-use-after-free)  # a false positive inside Boost.Statechart
