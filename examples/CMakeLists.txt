# Plugins of the example groups that have C++ user code, built into one folder that
# `scc run --plugin-path` (and the tests) use.
set(SCC_EXAMPLE_PLUGIN_DIR ${CMAKE_BINARY_DIR}/examples/plugins CACHE INTERNAL "")

function(scc_example_plugin group)
  add_library(${group}Plugin MODULE ${ARGN})
  target_link_libraries(${group}Plugin PRIVATE scc_runtime)
  set_target_properties(${group}Plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SCC_EXAMPLE_PLUGIN_DIR}
                                                  CXX_VISIBILITY_PRESET hidden)
  scc_warnings(${group}Plugin)
endfunction()

scc_example_plugin(StatisticsGroup Statistics/source/Statistics/statecharts/StatisticsGroup/Summarize.cpp)
