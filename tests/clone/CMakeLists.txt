# scc clone beyond the golden CLI tests (tests/cli/clone): a clone with C++ user code builds
# through scc_add_statechart_group and runs with the same result as its original.
if(SCC_WITH_TOOLING)
  add_test(NAME clone.user-code-builds-and-runs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clone-builds-and-runs.sh $<TARGET_FILE:scc>
                   $<TARGET_FILE:scc_runtime> ${PROJECT_SOURCE_DIR})
  set_tests_properties(clone.user-code-builds-and-runs PROPERTIES LABELS "clone;gen" TIMEOUT 900)
endif()

# Figure 8 on the simulated robots: PlaceObject on ARMAR, cloned for the iCub (ICubHandGroup
# reused), built, and the same test case run on the iCub, checked on the cube's final pose.
# The cloned skill groups have C++ user code, which only the Clang tooling rewrites.
if(SCC_WITH_TOOLING AND SCC_WITH_SIM)
  add_test(NAME clone.fig8-on-robots
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fig8-on-robots.sh $<TARGET_FILE:scc>
                   $<TARGET_FILE:scc_runtime> ${PROJECT_SOURCE_DIR} ${SCC_EXAMPLE_PLUGIN_DIR})
  set_tests_properties(clone.fig8-on-robots PROPERTIES LABELS "clone;sim" TIMEOUT 900)
endif()

# Unit tests of the name rules behind scc clone: Configuration keys (scc_clone) and the rename
# rules of the C++ rewriting (RenameRules.cpp needs no Clang, so it is compiled in directly).
add_executable(scc_clone_unit_tests unit/ConfigurationKeysTest.cpp unit/RenameRulesTest.cpp
                                    ${PROJECT_SOURCE_DIR}/scc/tooling/RenameRules.cpp)
target_link_libraries(scc_clone_unit_tests PRIVATE scc_clone scc_support GTest::gtest_main)
scc_warnings(scc_clone_unit_tests)
gtest_discover_tests(scc_clone_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "clone;unit")
