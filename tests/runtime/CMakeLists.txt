# Runtime tests: the executor on real-looking charts (data/) with user classes defined in the
# tests. The same tests run under ThreadSanitizer (label tsan), AddressSanitizer (label asan)
# and UndefinedBehaviorSanitizer (label ubsan); those builds compile the runtime into the test
# binary with instrumentation.
set(runtime_test_sources ConcurrencyTest.cpp ConditionsTest.cpp EventOrderTest.cpp HeldLevelTest.cpp LevelMutexTest.cpp LifecycleTest.cpp MappingTest.cpp PhaseTest.cpp PlainLeavesTest.cpp RemoteStatesTest.cpp)
set(runtime_test_defs SCC_RUNTIME_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                      SCC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

add_executable(scc_runtime_tests ${runtime_test_sources} ExamplesTest.cpp)
target_link_libraries(scc_runtime_tests PRIVATE scc_launch GTest::gtest_main)
target_compile_definitions(scc_runtime_tests PRIVATE ${runtime_test_defs})
scc_warnings(scc_runtime_tests)
add_dependencies(scc_runtime_tests SccUtilityPlugin)
gtest_discover_tests(scc_runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS runtime TIMEOUT 120)

get_target_property(runtime_sources scc_runtime SOURCES)
list(TRANSFORM runtime_sources PREPEND ${PROJECT_SOURCE_DIR}/scc/runtime/)
# The harness builds its programs from a workspace (scc/launch), with the same instrumentation.
list(APPEND runtime_sources ${PROJECT_SOURCE_DIR}/scc/launch/ProgramBuilder.cpp)
foreach(san IN ITEMS thread address undefined)
  if(san STREQUAL "thread")
    set(label tsan)
  elseif(san STREQUAL "address")
    set(label asan)
  else()
    set(label ubsan)
  endif()
  set(t scc_runtime_tests_${label})
  add_executable(${t} ${runtime_test_sources} ${runtime_sources})
  target_link_libraries(${t} PRIVATE scc_check Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
                                     ${CMAKE_DL_LIBS} GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE ${runtime_test_defs} SCC_BUILD_PLUGIN_DIR="${SCC_BUILD_PLUGIN_DIR}"
                                                     SCC_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_LIBDIR}/scc/plugins")
  # UBSan would only print and go on; -fno-sanitize-recover makes a finding fail the test.
  target_compile_options(${t} PRIVATE -fsanitize=${san} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g)
  target_link_options(${t} PRIVATE -fsanitize=${san} -fno-sanitize-recover=all)
  scc_warnings(${t})
  add_test(NAME runtime.${label} COMMAND ${t})
  set_tests_properties(runtime.${label} PROPERTIES LABELS ${label} TIMEOUT 600
                       ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1;ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
endforeach()

# The level lock without membarrier(2) (a kernel or seccomp filter that refuses it): unlock()
# is then a locked exchange. The tests that race posters against holders run that way too.
add_test(NAME runtime.no-membarrier
         COMMAND scc_runtime_tests --gtest_filter=LevelMutex.*:Concurrency.*:HeldLevel.*:PlainLeaves.*)
set_tests_properties(runtime.no-membarrier PROPERTIES LABELS runtime TIMEOUT 300 ENVIRONMENT SCC_NO_MEMBARRIER=1)

# The counter loop run long by scc run: flat memory, and a stop that comes.
add_test(NAME runtime.long-loop
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/long-loop.py $<TARGET_FILE:scc> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(runtime.long-loop PROPERTIES LABELS runtime TIMEOUT 300)
