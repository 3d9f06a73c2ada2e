string(REPLACE ";" "," schema_names "${SCC_SCHEMAS}")
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedSchemas.cpp)
set(schema_files ${SCC_SCHEMA_DIR}/common.xsd)
foreach(s IN LISTS SCC_SCHEMAS)
  list(APPEND schema_files ${SCC_SCHEMA_DIR}/${s}.xsd)
endforeach()
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DDIR=${SCC_SCHEMA_DIR} -DSCHEMAS=${schema_names}
          -P ${SCC_SCHEMA_DIR}/Embed.cmake
  DEPENDS ${schema_files} ${SCC_SCHEMA_DIR}/Embed.cmake
  COMMENT "Embedding the XSD schemas")

scc_library(scc_io
  SOURCES internal/Xml.cpp internal/Schemas.cpp internal/XmlOut.cpp
          Canonical.cpp ReadCommon.cpp ReadState.cpp ReadGroup.cpp ReadTests.cpp WriteState.cpp
          XmlTextWriter.cpp
          ${embedded}
  PUBLIC_DEPS scc_model
  PRIVATE_DEPS LibXml2::LibXml2)
