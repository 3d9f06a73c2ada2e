# The SccUtility plugin: shipped with scc, found on the default plugin path. Built like any
# user's group (scc generate and typed accessors), so XML-only charts take the generated path.
scc_add_statechart_group(SccUtilityPlugin GROUP SccUtility.scgxml OUTPUT_DIRECTORY ${SCC_BUILD_PLUGIN_DIR})
scc_warnings(SccUtilityPlugin)
set_target_properties(SccUtilityPlugin PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
install(TARGETS SccUtilityPlugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/scc/plugins)
