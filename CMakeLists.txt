cmake_minimum_required(VERSION 3.25)
project(scc VERSION 0.1.0 DESCRIPTION "ArmarX-format statechart toolchain" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(SCC_BUILD_TESTS "Build the test suite" ON)
option(SCC_BUILD_BENCH "Build the benchmarks" ON)
option(SCC_BUILD_FUZZ "Build the libFuzzer targets (needs clang 19)" OFF)
option(SCC_WITH_SIM "Build the ODE simulation (scc/sim/: libode-dev, liburdfdom-dev)" ON)
option(SCC_WITH_MIMALLOC "Link the scc executables with mimalloc (libmimalloc-dev)" ON)
option(SCC_WITH_TOOLING "Build scc clone's C++ rewriting and scc lint (Clang libtooling: libclang-19-dev, llvm-19-dev)" ON)

include(GNUInstallDirs)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SccWarnings)

find_package(PkgConfig REQUIRED)
find_package(LibXml2 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Where scc finds the packages it ships when it runs from the build tree; an installed scc uses
# <prefix>/share/scc/packages instead (see scc/support/Paths.cpp).
set(SCC_SOURCE_PACKAGES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/packages")

add_subdirectory(schemas)
add_subdirectory(scc)
add_subdirectory(scc/runtime)
# The Ice transport (remote states, offerers, components over Ice): its own layer, so that the
# core runtime stays free of Ice.
add_subdirectory(scc/wire)
if(SCC_WITH_SIM)
  add_subdirectory(scc/sim)
endif()
# The live view of a run and the replay of a trace (cpp-httplib).
add_subdirectory(scc/monitor)
add_subdirectory(scc/launch)
add_subdirectory(tools)

# scc_add_statechart_group() in this build tree: the scc built here and its runtime.
add_library(scc::runtime ALIAS scc_runtime)
set(SCC_EXECUTABLE $<TARGET_FILE:scc>)
set(SCC_EXECUTABLE_DEPENDS scc)
include(SccStatechartGroup)

add_subdirectory(examples)

if(SCC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SCC_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
# libFuzzer targets (clang only; build them explicitly, see tests/fuzz/README.md).
if(SCC_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

install(DIRECTORY packages/ DESTINATION ${CMAKE_INSTALL_DATADIR}/scc/packages
        PATTERN "*.cpp" EXCLUDE PATTERN "*.h" EXCLUDE PATTERN "CMakeLists.txt" EXCLUDE)
install(DIRECTORY templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/scc/templates)
install(DIRECTORY man/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 FILES_MATCHING PATTERN "*.1")
install(DIRECTORY man/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man5 FILES_MATCHING PATTERN "*.5")

# find_package(scc CONFIG): headers, the exported libraries and scc_add_statechart_group().
# The headers are the user's API: what generated code and a state's author include, as
# <scc/runtime/...>, and what those include in turn. Nothing that needs Clang, the CLI or
# Slice output. gen.install-and-build-out-of-tree compiles each installed header alone, so a
# header missing from this list fails there.
set(SCC_PUBLIC_HEADERS
    scc/model/ConditionExpression.h scc/model/Conversion.h scc/model/Type.h scc/model/Value.h
    scc/support/Expected.h
    scc/runtime/Condition.h scc/runtime/Event.h scc/runtime/EventTypes.h scc/runtime/GeneratedAccess.h scc/runtime/GeneratedState.h
    scc/runtime/Plugin.h scc/runtime/Program.h scc/runtime/StateRegistry.h scc/runtime/StatechartClock.h
    scc/runtime/StatechartContext.h scc/runtime/Types.h scc/runtime/UserState.h
    scc/runtime/components/ForceTorqueObserver.h scc/runtime/components/HandUnit.h
    scc/runtime/components/KinematicUnit.h scc/runtime/components/KinematicUnitObserver.h
    scc/runtime/components/Memory.h scc/runtime/components/HeadIKUnit.h
    scc/runtime/components/ConditionHandler.h scc/runtime/components/PlatformUnitObserver.h
    scc/runtime/components/SystemObserver.h scc/runtime/components/ObjectMemoryObserver.h
    scc/runtime/components/Observer.h scc/runtime/components/PlatformUnit.h
    scc/runtime/components/RobotStateComponent.h scc/runtime/components/Simulator.h
    scc/runtime/components/TCPControlUnit.h)
foreach(header IN LISTS SCC_PUBLIC_HEADERS)
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir})
endforeach()
install(EXPORT sccTargets NAMESPACE scc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scc)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/sccConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sccConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scc PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sccConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sccConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sccConfigVersion.cmake
              cmake/SccStatechartGroup.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scc)

# Plugins of the packages scc ships.
add_subdirectory(packages/SccUtility/source/SccUtility/statecharts/SccUtility)
