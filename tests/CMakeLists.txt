find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# The real ArmarX samples are read where they are (they must not be copied or edited).
set(SCC_SAMPLES_DIR "${PROJECT_SOURCE_DIR}/../shared/armarx-samples" CACHE PATH "The real ArmarX statechart samples")
get_filename_component(SCC_SAMPLES_DIR "${SCC_SAMPLES_DIR}" ABSOLUTE)
if(NOT EXISTS "${SCC_SAMPLES_DIR}/MANIFEST.txt")
  message(FATAL_ERROR "ArmarX samples not found at ${SCC_SAMPLES_DIR}; set SCC_SAMPLES_DIR")
endif()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(runtime)
add_subdirectory(gen)
add_subdirectory(clone)
add_subdirectory(ice)
if(SCC_WITH_SIM)
  add_subdirectory(sim)
endif()
