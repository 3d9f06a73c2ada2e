# Warnings in scc's own targets (not in third-party code). They are errors only when the
# developer or CI asks (SCC_WERROR, on in scripts/build.sh): a user's compiler or build type
# must never turn a new warning into a broken build.
option(SCC_WERROR "Treat warnings in scc's own code as errors (scripts/build.sh and CI turn it on)" OFF)

function(scc_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wno-missing-field-initializers)
  if(SCC_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC 12 reports -Wrestrict falsely on "literal" + std::string at -O3 (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  # Clang 19 reports libstdc++ 12's own use of the deprecated get_temporary_buffer (inside
  # std::stable_sort) as ours.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 19)
    target_compile_options(${target} PRIVATE -Wno-deprecated-declarations)
  endif()
endfunction()

# scc_library(name SOURCES ... DEPS ...): one shared library per compiler stage. Its usage
# requirements (C++20, include directories, dependencies) travel with the exported target.
function(scc_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} SHARED ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  scc_warnings(${name})
  install(TARGETS ${name} EXPORT sccTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${name})
endfunction()
