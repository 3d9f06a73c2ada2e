find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# The real ArmarX samples are read where they are (they must not be copied or edited). A clone
# alone has none: their tests are then left out, and configure says so. CI (CI set in the
# environment, or SCC_REQUIRE_SAMPLES=ON) must not lose them silently: there a missing folder is
# an error.
set(SCC_SAMPLES_DIR "${PROJECT_SOURCE_DIR}/../shared/armarx-samples" CACHE PATH "The real ArmarX statechart samples")
get_filename_component(SCC_SAMPLES_DIR "${SCC_SAMPLES_DIR}" ABSOLUTE)
set(require_samples OFF)
if("$ENV{CI}" MATCHES "^(1|[Tt][Rr][Uu][Ee]|[Yy][Ee][Ss]|[Oo][Nn])$")
  set(require_samples ON)
endif()
option(SCC_REQUIRE_SAMPLES "Fail to configure when the ArmarX samples are missing (default: on when CI is set)" ${require_samples})
if(EXISTS "${SCC_SAMPLES_DIR}/MANIFEST.txt")
  set(SCC_HAVE_SAMPLES ON)
elseif(SCC_REQUIRE_SAMPLES)
  message(FATAL_ERROR "ArmarX samples not found at ${SCC_SAMPLES_DIR} (no MANIFEST.txt), and they are required "
                      "(SCC_REQUIRE_SAMPLES, on under CI). Set -DSCC_SAMPLES_DIR=<folder of the samples>.")
else()
  set(SCC_HAVE_SAMPLES OFF)
endif()
# tests/cli and tests/gen count what they leave out into this property; the line is printed last.
set_property(GLOBAL PROPERTY SCC_SAMPLE_TESTS_LEFT_OUT 0)
function(scc_leave_out_sample_tests n)
  get_property(count GLOBAL PROPERTY SCC_SAMPLE_TESTS_LEFT_OUT)
  math(EXPR count "${count} + ${n}")
  set_property(GLOBAL PROPERTY SCC_SAMPLE_TESTS_LEFT_OUT ${count})
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(runtime)
add_subdirectory(gen)
add_subdirectory(clone)
add_subdirectory(ice)
add_subdirectory(monitor)
if(SCC_WITH_SIM)
  add_subdirectory(sim)
endif()

# The C++ is formatted with the repository's .clang-format (scripts/check-format.sh).
find_program(SCC_CLANG_FORMAT clang-format-19)
if(SCC_CLANG_FORMAT)
  add_test(NAME format.check COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(format.check PROPERTIES LABELS lint TIMEOUT 300 ENVIRONMENT CLANG_FORMAT=${SCC_CLANG_FORMAT})
else()
  message(STATUS "scc: clang-format-19 not found: ctest format.check is left out")
endif()

if(NOT SCC_HAVE_SAMPLES)
  get_property(left_out GLOBAL PROPERTY SCC_SAMPLE_TESTS_LEFT_OUT)
  message(STATUS "ArmarX samples not found at ${SCC_SAMPLES_DIR}: ${left_out} tests or test suites over the real samples (CLI, generated code, unit) are "
                 "left out; set -DSCC_SAMPLES_DIR=<folder with MANIFEST.txt> to run them")
endif()

# A short run of every fuzz target (tests/fuzz/smoke.sh): only where clang 19 is installed. It
# builds the targets with clang in a folder of its own (both cores: nothing else runs meanwhile).
find_program(SCC_CLANGXX19 clang++-19)
if(SCC_CLANGXX19)
  add_test(NAME fuzz.smoke COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fuzz/smoke.sh ${CMAKE_BINARY_DIR}/fuzz-smoke)
  set_tests_properties(fuzz.smoke PROPERTIES LABELS fuzz TIMEOUT 1800 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
                       ENVIRONMENT SCC_FUZZ_JOBS=2)
endif()
