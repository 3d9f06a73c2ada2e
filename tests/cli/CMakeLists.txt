# Each *.test file is one ctest test: a command line run on files, its exit status and its exact
# output (golden). See run-cli-test.sh for the format.
file(GLOB_RECURSE cli_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*.test)
foreach(t IN LISTS cli_tests)
  if(NOT SCC_HAVE_SAMPLES)
    file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${t} uses_samples REGEX "%samples" LIMIT_COUNT 1)
    if(uses_samples)
      scc_leave_out_sample_tests(1)
      continue()
    endif()
  endif()
  string(REGEX REPLACE "\\.test$" "" name "${t}")
  string(REPLACE "/" "." name "${name}")
  add_test(NAME cli.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-cli-test.sh $<TARGET_FILE:scc> ${SCC_SAMPLES_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${t} ${CMAKE_BINARY_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
  if(name MATCHES "^lint\\.")
    # Clang parses each user file with scc's headers: minutes on a loaded 2-core machine.
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT 900)
  endif()
endforeach()

add_test(NAME cli.badinput.unreadable-folder
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/unreadable-folder.sh $<TARGET_FILE:scc>
                 ${CMAKE_CURRENT_SOURCE_DIR}/badinput/data)
set_tests_properties(cli.badinput.unreadable-folder PROPERTIES LABELS cli TIMEOUT 60 SKIP_RETURN_CODE 77)

# Signals in the phases around the chart's run: FIFOs as --trace/--result, offerers starting.
add_test(NAME cli.run.pre-chart-signals
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/pre-chart-signals.py $<TARGET_FILE:scc>
                 ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli.run.pre-chart-signals PROPERTIES LABELS cli TIMEOUT 120)

# scc dot's DOT of every example state through Graphviz (dot, neato -n), and --svg's file;
# skipped where Graphviz is not installed.
add_test(NAME cli.dot.render-examples
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/dot/scripts/render-examples.py $<TARGET_FILE:scc>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.dot.render-examples PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)

# Every rule of Rules.def has a man page entry and a golden test.
add_test(NAME cli.rule-catalogue COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/rule-catalogue.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.rule-catalogue PROPERTIES LABELS cli TIMEOUT 60)

# The layering of ARCHITECTURE.md: no #include edge a layer may not have.
add_test(NAME cli.include-edges COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/include-edges.py ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.include-edges PROPERTIES LABELS cli TIMEOUT 60)
# The component table (scc/model/Components.def) against the Slice and the man pages.
add_test(NAME cli.component-catalogue COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/component-catalogue.py ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.component-catalogue PROPERTIES LABELS cli TIMEOUT 60)
# The examples' own statechart tests (examples/*/*.sctest.xml) through scc test, with the
# examples' plugins and a JUnit report checked against tests/cli/test/junit.xsd.
add_test(NAME scctest.examples
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/scripts/examples.sh $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR}
                 ${SCC_EXAMPLE_PLUGIN_DIR} $<IF:$<BOOL:${SCC_WITH_SIM}>,ON,OFF>)
set_tests_properties(scctest.examples PROPERTIES LABELS scctest TIMEOUT 600)
