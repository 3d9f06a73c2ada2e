
scc_library(scc_runtime
  SOURCES AsymmetricFence.cpp Condition.cpp Conversions.cpp Dispatch.cpp GeneratedAccess.cpp Instance.cpp LevelMutex.cpp observers/LocalConditionHandler.cpp observers/ObserverBase.cpp PluginLoader.cpp Program.cpp SharedClock.cpp Statechart.cpp StatechartVisits.cpp
          StatechartClock.cpp StatechartContext.cpp StateRegistry.cpp TimerService.cpp Trace.cpp Types.cpp UserState.cpp
          VisitRunner.cpp WorkerPool.cpp
  PUBLIC_DEPS scc_json Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# The dispatch path calls between the runtime's own functions: let GCC inline and call them
# directly instead of through the PLT (nobody interposes them).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(scc_runtime PRIVATE -fno-semantic-interposition)
endif()
set(SCC_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/scc/plugins CACHE INTERNAL "")
target_compile_definitions(scc_runtime PRIVATE SCC_BUILD_PLUGIN_DIR="${SCC_BUILD_PLUGIN_DIR}"
                                               SCC_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_LIBDIR}/scc/plugins")

