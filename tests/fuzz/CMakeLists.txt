# libFuzzer targets over the reading and validation pipeline (see README.md). Only built with
# -DSCC_BUILD_FUZZ=ON and clang; never part of the normal build or of CI.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SCC_BUILD_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-19 -DCMAKE_C_COMPILER=clang-19")
endif()

# The scc sources the targets need, compiled again here with coverage instrumentation
# (-fsanitize=fuzzer-no-link): linking the normal shared libraries would leave the code under
# test invisible to the fuzzer. The libraries' own source lists are the one place they are named.
set(fuzz_scc_sources)
foreach(lib scc_support scc_model scc_json scc_io scc_resolve scc_check)
  get_target_property(dir ${lib} SOURCE_DIR)
  get_target_property(srcs ${lib} SOURCES)
  foreach(s IN LISTS srcs)
    if(s MATCHES "EmbeddedSchemas\\.cpp$")
      continue()  # generated below, in this folder
    endif()
    if(NOT IS_ABSOLUTE "${s}")
      set(s "${dir}/${s}")
    endif()
    list(APPEND fuzz_scc_sources "${s}")
  endforeach()
endforeach()

# The embedded XSDs, generated here too: a custom command's output can only be used by targets
# of the folder that declares it.
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedSchemas.cpp)
string(REPLACE ";" "," schema_names "${SCC_SCHEMAS}")
set(schema_files ${SCC_SCHEMA_DIR}/common.xsd)
foreach(s IN LISTS SCC_SCHEMAS)
  list(APPEND schema_files ${SCC_SCHEMA_DIR}/${s}.xsd)
endforeach()
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DDIR=${SCC_SCHEMA_DIR} -DSCHEMAS=${schema_names}
          -P ${SCC_SCHEMA_DIR}/Embed.cmake
  DEPENDS ${schema_files} ${SCC_SCHEMA_DIR}/Embed.cmake
  COMMENT "Embedding the XSD schemas (fuzz build)")

# AddressSanitizer and UndefinedBehaviorSanitizer, undefined behaviour aborting (so that libFuzzer
# keeps the input); SCC_FUZZ_SANITIZE=address alone runs a little faster.
set(SCC_FUZZ_SANITIZE "address,undefined" CACHE STRING "Sanitizers of the fuzz targets")
set(fuzz_flags -fsanitize=${SCC_FUZZ_SANITIZE} -fno-omit-frame-pointer)
if(SCC_FUZZ_SANITIZE MATCHES "undefined")
  list(APPEND fuzz_flags -fno-sanitize-recover=undefined)
endif()

add_library(scc_fuzz_core OBJECT ${fuzz_scc_sources} ${embedded})
target_include_directories(scc_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scc_fuzz_core PUBLIC LibXml2::LibXml2 nlohmann_json::nlohmann_json)
target_compile_definitions(scc_fuzz_core PRIVATE SCC_SOURCE_PACKAGES_DIR="${SCC_SOURCE_PACKAGES_DIR}")
target_compile_options(scc_fuzz_core PRIVATE -fsanitize=fuzzer-no-link ${fuzz_flags})
scc_warnings(scc_fuzz_core)
# libstdc++ 12's own std::stable_sort calls the deprecated std::get_temporary_buffer; clang 19
# reports that at the caller's instantiation, so the warning is about the header, not scc.
target_compile_options(scc_fuzz_core PRIVATE -Wno-deprecated-declarations)
# "Did you mean" compares the word with every candidate, character by character: tracing those
# comparisons gives the fuzzer nothing to steer by and cost 5% of fuzz_read_validate's time.
set_source_files_properties(${PROJECT_SOURCE_DIR}/scc/support/Text.cpp PROPERTIES
                            COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)

function(scc_fuzz_target name)
  add_executable(${name} ${name}.cpp SanitizerOptions.cpp)
  # Linking the object library links its objects.
  target_link_libraries(${name} PRIVATE scc_fuzz_core)
  target_compile_definitions(${name} PRIVATE SCC_VERSION="${PROJECT_VERSION}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${fuzz_flags})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${fuzz_flags})
  scc_warnings(${name})
endfunction()

scc_fuzz_target(fuzz_read_validate)
scc_fuzz_target(fuzz_values)
scc_fuzz_target(fuzz_conditions)
scc_fuzz_target(fuzz_profiles)

# The offerer's side of the wire: the Slice code of RemoteStateOfferer.ice, generated here too,
# and scc's decoding of the parameters (IceValues.cpp), against the system's Ice library.
find_package(Ice 3.7 REQUIRED COMPONENTS Ice++11)
set(fuzz_slice_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/scc/wire)
set(fuzz_slice_cpp ${fuzz_slice_dir}/RemoteStateOfferer.cpp)
add_custom_command(
  OUTPUT ${fuzz_slice_dir}/RemoteStateOfferer.h ${fuzz_slice_cpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fuzz_slice_dir}
  COMMAND ${Ice_SLICE2CPP_EXECUTABLE} -I${Ice_SLICE_DIR} -I${PROJECT_SOURCE_DIR} --include-dir
          scc/wire --output-dir ${fuzz_slice_dir}
          ${PROJECT_SOURCE_DIR}/scc/wire/RemoteStateOfferer.ice
  DEPENDS ${PROJECT_SOURCE_DIR}/scc/wire/RemoteStateOfferer.ice
  COMMENT "slice2cpp RemoteStateOfferer.ice (fuzz build)")
set_source_files_properties(${fuzz_slice_cpp} PROPERTIES COMPILE_OPTIONS "-w")
scc_fuzz_target(fuzz_ice_params)
target_sources(fuzz_ice_params PRIVATE ${fuzz_slice_cpp}
                                       ${PROJECT_SOURCE_DIR}/scc/wire/IceValues.cpp)
target_include_directories(fuzz_ice_params SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(fuzz_ice_params PRIVATE ICE_CPP11_MAPPING)
target_link_libraries(fuzz_ice_params PRIVATE Ice::Ice++11)

# The offerer's bookkeeping of visits (fuzz_offerer): the servant (OffererServant.cpp) with a
# runtime::VisitRunner over a group compiled by the launcher's program builder, so the runtime is
# compiled here too, with coverage.
set(fuzz_runtime_sources)
get_target_property(dir scc_runtime SOURCE_DIR)
get_target_property(srcs scc_runtime SOURCES)
foreach(s IN LISTS srcs)
  if(NOT IS_ABSOLUTE "${s}")
    set(s "${dir}/${s}")
  endif()
  list(APPEND fuzz_runtime_sources "${s}")
endforeach()
add_library(scc_fuzz_runtime OBJECT ${fuzz_runtime_sources}
                                    ${PROJECT_SOURCE_DIR}/scc/launch/ProgramBuilder.cpp
                                    ${PROJECT_SOURCE_DIR}/scc/launch/WorkspaceLibrary.cpp)
target_link_libraries(scc_fuzz_runtime PUBLIC scc_fuzz_core Eigen3::Eigen Threads::Threads
                                              ${CMAKE_DL_LIBS})
target_compile_definitions(scc_fuzz_runtime
                           PRIVATE $<TARGET_PROPERTY:scc_runtime,COMPILE_DEFINITIONS>)
target_compile_options(scc_fuzz_runtime PRIVATE -fsanitize=fuzzer-no-link ${fuzz_flags}
                                                -Wno-deprecated-declarations)
scc_warnings(scc_fuzz_runtime)
scc_fuzz_target(fuzz_offerer)
target_sources(fuzz_offerer PRIVATE ${fuzz_slice_cpp} ${PROJECT_SOURCE_DIR}/scc/wire/IceValues.cpp
                                    ${PROJECT_SOURCE_DIR}/scc/wire/OffererServant.cpp
                                    ${PROJECT_SOURCE_DIR}/scc/wire/VisitProgress.cpp)
target_include_directories(fuzz_offerer SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(fuzz_offerer PRIVATE ICE_CPP11_MAPPING)
# Both object libraries: an object library's objects are linked only where it is named.
target_link_libraries(fuzz_offerer PRIVATE scc_fuzz_runtime scc_fuzz_core Ice::Ice++11)
