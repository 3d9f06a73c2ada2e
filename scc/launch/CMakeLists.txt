# scc_launch: what starts a run, between the runtime and the programs of tools/: the program
# builder (workspace -> runtime::Program), the group plugins, the offerer processes of a
# distributed run, the signals of a run, the simulated robot of `scc run --scene`, and the
# IceGrid descriptor of `scc deploy`.
set(launch_sources ProgramBuilder.cpp WorkspaceLibrary.cpp TopGroup.cpp Offerer.cpp GroupPlugins.cpp DistributedRun.cpp RunSignals.cpp
                   MonitorRun.cpp Breakpoints.cpp
                   DeployDescriptor.cpp)
if(SCC_WITH_SIM)
  list(APPEND launch_sources SimRun.cpp SimRecord.cpp SimScenario.cpp)
else()
  list(APPEND launch_sources SimRunDisabled.cpp)
endif()
scc_library(scc_launch
  SOURCES ${launch_sources}
  PUBLIC_DEPS scc_check scc_runtime scc_wire scc_monitor
  PRIVATE_DEPS LibXml2::LibXml2)  # the deploy descriptor and the scenario files
if(SCC_WITH_SIM)
  target_link_libraries(scc_launch PUBLIC scc_sim_units)
endif()
