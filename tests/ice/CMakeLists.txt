# Distributed statecharts over Ice with real scc-offerer processes: crash recovery,
# callers that die, events to remote instances (GoogleTest), and scc run's process handling
# (scripts: the CrashTest example 200 times, signals and time-outs leave no offerer behind).
add_library(IceTestPlugin MODULE plugin/IceTestStates.cpp)
target_link_libraries(IceTestPlugin PRIVATE scc_runtime)
set_target_properties(IceTestPlugin PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
scc_warnings(IceTestPlugin)

# The plan-step source of examples/Planning (DynamicRemoteState, paper Figure 15), next to the
# other example plugins; the golden tests tests/cli/run/planning-*.test run it.
add_library(PlanningSkillsGroupPlugin MODULE
            ${PROJECT_SOURCE_DIR}/examples/Planning/source/Planning/statecharts/PlanningSkillsGroup/NextPlanStep.cpp)
target_link_libraries(PlanningSkillsGroupPlugin PRIVATE scc_runtime)
set_target_properties(PlanningSkillsGroupPlugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SCC_EXAMPLE_PLUGIN_DIR}
                                                           PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
scc_warnings(PlanningSkillsGroupPlugin)

add_executable(scc_ice_tests CrashRecoveryTest.cpp RemoteEventsTest.cpp ComponentDependencyTest.cpp LargeParamsTest.cpp
                             AccessControlTest.cpp
                             IceConditionsTest.cpp)
target_link_libraries(scc_ice_tests PRIVATE scc_launch GTest::gtest_main GTest::gmock)
target_compile_definitions(scc_ice_tests PRIVATE SCC_ICE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                 SCC_RUNTIME_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/runtime/data"
                                                 SCC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                 SCC_OFFERER="$<TARGET_FILE:scc-offerer>"
                                                 SCC_BINARY="$<TARGET_FILE:scc>"
                                                 SCC_ICE_TEST_PLUGIN="$<TARGET_FILE:IceTestPlugin>")
scc_warnings(scc_ice_tests)
add_dependencies(scc_ice_tests scc scc-offerer IceTestPlugin)
gtest_discover_tests(scc_ice_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ice TIMEOUT 120)

# The robot components over Ice against a simulated robot's (needs scc/sim/): each unit and
# observer driven through its Ice adapter, and a group in an offerer using a simulation that runs
# in scc run (--sim-offerers).
if(SCC_WITH_SIM)
  add_executable(scc_ice_sim_tests IceUnitsTest.cpp SimOverIceTest.cpp)
  target_link_libraries(scc_ice_sim_tests PRIVATE scc_wire scc_sim_units GTest::gtest_main GTest::gmock)
  target_compile_definitions(scc_ice_sim_tests PRIVATE SCC_ICE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                       SCC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                       SCC_BINARY="$<TARGET_FILE:scc>"
                                                       SCC_OFFERER="$<TARGET_FILE:scc-offerer>"
                                                       SCC_ICE_TEST_PLUGIN="$<TARGET_FILE:IceTestPlugin>")
  scc_warnings(scc_ice_sim_tests)
  add_dependencies(scc_ice_sim_tests scc scc-offerer IceTestPlugin)
  gtest_discover_tests(scc_ice_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ice TIMEOUT 120)
endif()

# The scripts drive the real scc run; they record every offerer's PID through SCC_OFFERER.
add_test(NAME ice.crash-test-200
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/crash-test.sh $<TARGET_FILE:scc> $<TARGET_FILE:scc-offerer>
                 ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME ice.run-leaves-no-offerer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/run-leaves-no-offerer.sh $<TARGET_FILE:scc>
                 $<TARGET_FILE:scc-offerer> $<TARGET_FILE:IceTestPlugin> ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME ice.offerer-hygiene
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/offerer-hygiene.sh $<TARGET_FILE:scc>
                 $<TARGET_FILE:scc-offerer> $<TARGET_FILE:IceTestPlugin> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(ice.crash-test-200 ice.run-leaves-no-offerer ice.offerer-hygiene PROPERTIES LABELS ice TIMEOUT 120)

# scc deploy + IceGrid across two network namespaces (needs CAP_NET_ADMIN, else skipped).
add_test(NAME ice.icegrid-netns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/icegrid-netns.sh $<TARGET_FILE:scc> $<TARGET_FILE:scc-offerer>
                 ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(ice.icegrid-netns PROPERTIES LABELS "ice;netns" TIMEOUT 180 SKIP_RETURN_CODE 77)
