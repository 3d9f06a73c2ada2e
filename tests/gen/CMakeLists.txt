# scc generate: the generated code compiles (for every real sample and example), code that
# must not compile does not, regeneration is minimal, and the installed CMake package works.
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(gen_flags "-std=c++20 -fPIC -I${PROJECT_SOURCE_DIR} -I${eigen_include}")

file(GLOB_RECURSE example_groups ${PROJECT_SOURCE_DIR}/examples/*.scgxml ${PROJECT_SOURCE_DIR}/packages/*.scgxml)
if(SCC_HAVE_SAMPLES)
  file(GLOB_RECURSE sample_groups ${SCC_SAMPLES_DIR}/*.scgxml)
  add_test(NAME gen.samples-compile
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compile-generated.sh $<TARGET_FILE:scc> ${CMAKE_CXX_COMPILER}
                   "${gen_flags}" ${SCC_SAMPLES_DIR} ${sample_groups})
  set_tests_properties(gen.samples-compile PROPERTIES LABELS gen TIMEOUT 900)
else()
  scc_leave_out_sample_tests(1)
endif()
add_test(NAME gen.examples-compile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compile-generated.sh $<TARGET_FILE:scc> ${CMAKE_CXX_COMPILER}
                 "${gen_flags}" ${PROJECT_SOURCE_DIR}/examples ${example_groups})
set_tests_properties(gen.examples-compile PROPERTIES LABELS gen TIMEOUT 900)

set(statistics ${PROJECT_SOURCE_DIR}/examples/Statistics/source/Statistics/statecharts/StatisticsGroup)
foreach(case IN ITEMS read_missing_parameter:getnoSuchParameter
                      string_to_float_output:cannot\ convert|no\ matching
                      set_on_input:setvalues
                      emit_undeclared_event:constraints|no\ matching
                      emit_event_of_other_state:constraints|no\ matching)
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 expect)
  add_test(NAME gen.must-not-compile.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compile-must-fail.sh $<TARGET_FILE:scc> ${CMAKE_CXX_COMPILER}
                   "${gen_flags}" ${statistics}/StatisticsGroup.scgxml ${CMAKE_CURRENT_SOURCE_DIR}/mustfail/${name}.cpp
                   "${expect}")
  set_tests_properties(gen.must-not-compile.${name} PROPERTIES LABELS gen TIMEOUT 300)
endforeach()

add_test(NAME gen.regenerate-changes-one-header
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regenerate.sh $<TARGET_FILE:scc> ${statistics})
set_tests_properties(gen.regenerate-changes-one-header PROPERTIES LABELS gen TIMEOUT 120)

add_test(NAME gen.install-and-build-out-of-tree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install-and-build.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/outoftree)
set_tests_properties(gen.install-and-build-out-of-tree PROPERTIES LABELS "gen;install" TIMEOUT 900)

# User code written the ArmarX way, built with scc_add_statechart_group (tests/cli/run/armarx-style-*).
add_subdirectory(armarxstyle/ArmarxStyle/source/ArmarxStyle/statecharts/ArmarxStyleGroup)
