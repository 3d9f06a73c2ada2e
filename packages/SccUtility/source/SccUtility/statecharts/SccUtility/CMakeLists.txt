# The SccUtility plugin: shipped with scc, found on the default plugin path.
add_library(SccUtilityPlugin MODULE UtilityStates.cpp)
target_link_libraries(SccUtilityPlugin PRIVATE scc_runtime)
set_target_properties(SccUtilityPlugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SCC_BUILD_PLUGIN_DIR}
                                                  PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
scc_warnings(SccUtilityPlugin)
set_target_properties(SccUtilityPlugin PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
install(TARGETS SccUtilityPlugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/scc/plugins)
