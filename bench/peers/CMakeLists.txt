# The peer statechart libraries of bench/peers/run.sh: the three charts of bench/peers/charts in
# Boost.Statechart, Boost.MSM and Qt 6 SCXML, one program per library and chart. A standalone
# project, not part of scc's build, so that Qt never becomes a dependency of scc:
#   cmake -S bench/peers -B bench/peers/build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake_minimum_required(VERSION 3.16)
project(scc_peers LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Boost 1.70 REQUIRED)

function(peer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endfunction()

foreach(chart counter flat deep)
  peer(peers_statechart_${chart} statechart_${chart}.cpp)
  target_link_libraries(peers_statechart_${chart} PRIVATE Boost::headers)
  # GCC 12 reports a use after free inside Boost.Statechart's intrusive_ptr release when it
  # inlines a state's construction (a false positive: the count is read before the delete).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
    target_compile_options(peers_statechart_${chart} PRIVATE -Wno-use-after-free)
  endif()

  peer(peers_msm_${chart} msm_${chart}.cpp)
  target_link_libraries(peers_msm_${chart} PRIVATE Boost::headers)
  # Boost 1.74's MSM back-end declares its constructors as state_machine<A0,...>(), which C++20
  # refuses (a template-id as a constructor name); it compiles as C++17.
  set_target_properties(peers_msm_${chart} PROPERTIES CXX_STANDARD 17)
  # Boost 1.74's MSM includes headers that Boost has deprecated since; it only prints notes.
  target_compile_definitions(peers_msm_${chart} PRIVATE BOOST_BIND_GLOBAL_PLACEHOLDERS
                                                        BOOST_ALLOW_DEPRECATED_HEADERS)
endforeach()

find_package(Qt6 COMPONENTS Core Scxml QUIET)
if(NOT Qt6Scxml_FOUND)
  message(STATUS "Qt 6 SCXML not found (Debian: qt6-scxml-dev): the Qt peers are not built")
  return()
endif()

set(CMAKE_AUTOMOC ON)
foreach(chart counter flat deep)
  peer(peers_qt_${chart} qt_${chart}.cpp qt_${chart}_data.h)
  qt6_add_statecharts(peers_qt_${chart} scxml/${chart}_cpp.scxml scxml/${chart}_ecma.scxml
                      scxml/${chart}_null.scxml)
  target_link_libraries(peers_qt_${chart} PRIVATE Qt6::Core Qt6::Scxml)
endforeach()
