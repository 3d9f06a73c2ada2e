# scc clone beyond the golden CLI tests (tests/cli/clone): a clone with C++ user code builds
# through scc_add_statechart_group and runs with the same result as its original.
if(SCC_WITH_TOOLING)
  add_test(NAME clone.user-code-builds-and-runs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clone-builds-and-runs.sh $<TARGET_FILE:scc>
                   $<TARGET_FILE:scc_runtime> ${PROJECT_SOURCE_DIR})
  set_tests_properties(clone.user-code-builds-and-runs PROPERTIES LABELS "clone;gen" TIMEOUT 900)
endif()
