# scc_add_statechart_group(<target> GROUP <file.scgxml>
#                          [SOURCES <user .cpp files>]      default: the *.cpp beside the group file
#                          [USER_CODE_DIR <dir>]            where <State>.h are; default: the group's folder
#                          [PACKAGE_PATH <dir>...]          for RemoteStates into other groups
#                          [OUTPUT_DIRECTORY <dir>])        where lib<Group>Plugin.so goes
#
# Runs `scc generate` at build time (again whenever an XML file of the group, or of a group it
# uses, changes) and builds the group's plugin library from the generated entry point and the
# user sources. The generated headers are rewritten only when their content changes, so a
# changed state recompiles only its own code.
#
# The file names are known at configure time: the group file's <State filename> entries are
# read here, and CMake re-runs when the group file changes.

function(scc_add_statechart_group target)
  cmake_parse_arguments(ARG "" "GROUP;USER_CODE_DIR;OUTPUT_DIRECTORY" "SOURCES;PACKAGE_PATH" ${ARGN})
  if(NOT ARG_GROUP)
    message(FATAL_ERROR "scc_add_statechart_group(${target}): GROUP <file.scgxml> is required")
  endif()
  get_filename_component(group_file "${ARG_GROUP}" ABSOLUTE)
  if(NOT EXISTS "${group_file}")
    message(FATAL_ERROR "scc_add_statechart_group(${target}): ${group_file} does not exist")
  endif()
  get_filename_component(group_dir "${group_file}" DIRECTORY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${group_file}")

  file(READ "${group_file}" group_xml)
  if(NOT group_xml MATCHES "<StatechartGroup[^>]*[ \t\r\n]name=\"([^\"]+)\"")
    message(FATAL_ERROR "scc_add_statechart_group(${target}): no <StatechartGroup name> in ${group_file}; "
                        "run scc validate on it")
  endif()
  set(group_name "${CMAKE_MATCH_1}")
  string(REGEX MATCHALL "<State[ \t\r\n][^>]*filename=\"[^\"]+\"" entries "${group_xml}")

  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}.generated")
  set(out_dir "${gen_dir}/${group_name}")
  set(plugin_cpp "${out_dir}/${group_name}Plugin.generated.cpp")
  set(outputs "${plugin_cpp}" "${out_dir}/${group_name}StatechartContext.generated.h" "${out_dir}/.clang-format")
  foreach(entry IN LISTS entries)
    string(REGEX REPLACE ".*filename=\"([^\"]+)\"" "\\1" state_file "${entry}")
    get_filename_component(state "${state_file}" NAME_WE)
    list(APPEND outputs "${out_dir}/${state}.generated.h")
  endforeach()

  set(user_dir "${group_dir}")
  if(ARG_USER_CODE_DIR)
    get_filename_component(user_dir "${ARG_USER_CODE_DIR}" ABSOLUTE)
  endif()
  if(NOT ARG_SOURCES)
    file(GLOB ARG_SOURCES CONFIGURE_DEPENDS "${user_dir}/*.cpp")
  endif()
  # Which states have user classes is decided by the <State>.h files: a new one regenerates.
  file(GLOB user_headers CONFIGURE_DEPENDS "${user_dir}/*.h")

  set(package_args)
  foreach(p IN LISTS ARG_PACKAGE_PATH)
    get_filename_component(p "${p}" ABSOLUTE)
    list(APPEND package_args --package-path "${p}")
  endforeach()

  add_custom_command(
    OUTPUT ${outputs}
    COMMAND "${SCC_EXECUTABLE}" generate ${package_args} -o "${gen_dir}" --user-code "${user_dir}"
            --depfile "${gen_dir}/${group_name}.d" --no-caret "${group_file}"
    DEPENDS "${group_file}" ${user_headers} ${SCC_EXECUTABLE_DEPENDS}
    DEPFILE "${gen_dir}/${group_name}.d"
    COMMENT "scc generate ${group_name}"
    VERBATIM)

  add_library(${target} MODULE ${ARG_SOURCES} "${plugin_cpp}")
  target_include_directories(${target} PRIVATE "${out_dir}" "${user_dir}")
  target_link_libraries(${target} PRIVATE scc::runtime)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME "${group_name}Plugin" PREFIX "lib"
                                             CXX_VISIBILITY_PRESET hidden)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  endif()
  set_property(TARGET ${target} PROPERTY SCC_GROUP_NAME "${group_name}")
  set_property(TARGET ${target} PROPERTY SCC_GENERATED_DIR "${out_dir}")
endfunction()
