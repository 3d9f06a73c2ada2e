# A group and its clone built the way a user builds groups, with scc_add_statechart_group,
# against the scc of the build tree (clone-builds-and-runs.sh and fig8-on-robots.sh pass the paths).
cmake_minimum_required(VERSION 3.25)
project(ClonedGroups LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
add_compile_options(-Wall -Wextra -Werror)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(scc::runtime SHARED IMPORTED)
set_target_properties(scc::runtime PROPERTIES IMPORTED_LOCATION "${SCC_RUNTIME_LIBRARY}"
                                              INTERFACE_INCLUDE_DIRECTORIES "${SCC_SOURCE_DIR}"
                                              INTERFACE_LINK_LIBRARIES Eigen3::Eigen)
include(${SCC_SOURCE_DIR}/cmake/SccStatechartGroup.cmake)
if(ORIGINAL_GROUP)
  scc_add_statechart_group(OriginalPlugin GROUP "${ORIGINAL_GROUP}" OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/original)
  scc_add_statechart_group(ClonePlugin GROUP "${CLONE_GROUP}" OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/clone)
endif()
# GROUPS: a list of groups (the clones of figure 8), each its own plugin in plugins/; their
# RemoteStates resolve on PACKAGE_PATH (a list too).
foreach(group IN LISTS GROUPS)
  get_filename_component(name "${group}" NAME_WE)
  scc_add_statechart_group(${name}Plugin GROUP "${group}" PACKAGE_PATH ${PACKAGE_PATH}
                           OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
endforeach()
