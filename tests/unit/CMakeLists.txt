file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
if(NOT SCC_HAVE_SAMPLES)
  # RoundTripTest (two tests) is all about the samples; three more are under #ifdef SCC_SAMPLES_DIR.
  list(REMOVE_ITEM unit_sources ${CMAKE_CURRENT_SOURCE_DIR}/RoundTripTest.cpp)
  scc_leave_out_sample_tests(5)
endif()
add_executable(scc_unit_tests ${unit_sources})
target_link_libraries(scc_unit_tests PRIVATE scc_check scc_testing GTest::gtest_main GTest::gmock nlohmann_json::nlohmann_json)
target_compile_definitions(scc_unit_tests PRIVATE SCC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                  $<$<BOOL:${SCC_HAVE_SAMPLES}>:SCC_SAMPLES_DIR="${SCC_SAMPLES_DIR}">)
scc_warnings(scc_unit_tests)
gtest_discover_tests(scc_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
