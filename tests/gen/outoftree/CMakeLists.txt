# A user's project outside scc's source tree, built against an installed scc. It sets no C++
# standard and no include path: find_package(scc) brings them (README, "Writing a state in C++",
# "4. Building the plugin").
cmake_minimum_required(VERSION 3.25)
project(GreeterProject LANGUAGES CXX)
find_package(scc 0.1 CONFIG REQUIRED)
scc_add_statechart_group(GreeterPlugin GROUP Greeter/source/Greeter/statecharts/GreeterGroup/GreeterGroup.scgxml)

# The test's own check (install-and-build.sh turns it on): every installed header compiles on
# its own with what scc::runtime carries, so the installed list is closed.
option(CHECK_INSTALLED_HEADERS "Compile each installed scc header alone" OFF)
if(CHECK_INSTALLED_HEADERS)
  get_target_property(include_dirs scc::scc_runtime INTERFACE_INCLUDE_DIRECTORIES)
  list(GET include_dirs 0 include_dir)
  file(GLOB_RECURSE headers RELATIVE "${include_dir}" "${include_dir}/scc/*.h")
  set(sources)
  foreach(header IN LISTS headers)
    string(MAKE_C_IDENTIFIER "${header}" name)
    file(WRITE "${CMAKE_BINARY_DIR}/headers/${name}.cpp" "#include <${header}>\n")
    list(APPEND sources "${CMAKE_BINARY_DIR}/headers/${name}.cpp")
  endforeach()
  add_library(installed_headers OBJECT ${sources})
  target_link_libraries(installed_headers PRIVATE scc::runtime)
endif()
