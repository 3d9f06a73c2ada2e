# scc_wire: the Slice interfaces (compiled by slice2cpp) and the Ice transport of the
# runtime: remote states, the offerer's servant, the launcher's locator, components over Ice.
find_package(Ice 3.7 REQUIRED COMPONENTS Ice++11)

set(slice_files RemoteStateOfferer.ice Components.ice Conditions.ice)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(generated_sources)
foreach(ice IN LISTS slice_files)
  get_filename_component(base ${ice} NAME_WE)
  set(out_h ${generated_dir}/scc/wire/${base}.h)
  set(out_cpp ${generated_dir}/scc/wire/${base}.cpp)
  add_custom_command(OUTPUT ${out_h} ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_dir}/scc/wire
    COMMAND ${Ice_SLICE2CPP_EXECUTABLE} -I${Ice_SLICE_DIR} -I${PROJECT_SOURCE_DIR} --include-dir scc/wire
            --output-dir ${generated_dir}/scc/wire ${CMAKE_CURRENT_SOURCE_DIR}/${ice}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${ice}
    COMMENT "slice2cpp ${ice}")
  list(APPEND generated_sources ${out_cpp})
endforeach()
# Generated code is not ours to keep warning-free.
set_source_files_properties(${generated_sources} PROPERTIES COMPILE_OPTIONS "-w")

scc_library(scc_wire
  SOURCES ${generated_sources} IceValues.cpp IceSetup.cpp RunSecret.cpp IceRemoteStates.cpp OffererServant.cpp VisitProgress.cpp LocalLocator.cpp
          OffererLauncher.cpp IceComponents.cpp ComponentWire.cpp ComponentKinds.cpp ComponentServer.cpp
          IceKinematicUnit.cpp IceHandUnit.cpp IcePlatformUnit.cpp IceTCPControlUnit.cpp IceRobotStateComponent.cpp
          IceObservers.cpp IceConditions.cpp
  PUBLIC_DEPS scc_runtime Ice::Ice++11
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(scc_wire SYSTEM PUBLIC $<BUILD_INTERFACE:${generated_dir}>)
target_compile_definitions(scc_wire PUBLIC ICE_CPP11_MAPPING)
