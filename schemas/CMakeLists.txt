# The XSDs are embedded into scc_io (see scc/io/CMakeLists.txt) and installed for other tools.
set(SCC_SCHEMAS group state profiles test CACHE INTERNAL "")
set(SCC_SCHEMA_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
install(FILES group.xsd state.xsd profiles.xsd test.xsd common.xsd DESTINATION ${CMAKE_INSTALL_DATADIR}/scc/schemas)
