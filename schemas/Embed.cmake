# Turns the XSDs into a C++ source so that scc validates without finding files at run time.
# xs:include of common.xsd is inlined (libxml2 would otherwise have to load it by URL).
# Usage: cmake -DOUT=... -DDIR=... -DSCHEMAS=group,state,profiles -P Embed.cmake
string(REPLACE "," ";" SCHEMAS "${SCHEMAS}")
file(READ "${DIR}/common.xsd" common)
string(REGEX REPLACE ".*<xs:schema[^>]*>" "" common "${common}")
string(REGEX REPLACE "</xs:schema>.*" "" common "${common}")
set(body "// Generated from schemas/*.xsd by schemas/Embed.cmake. Do not edit.\n")
string(APPEND body "#include <string_view>\nnamespace scc::io::detail {\n")
foreach(name IN LISTS SCHEMAS)
  file(READ "${DIR}/${name}.xsd" xsd)
  string(REPLACE "<xs:include schemaLocation=\"common.xsd\"/>" "${common}" xsd "${xsd}")
  string(APPEND body "extern const std::string_view kSchema_${name};\n")
  string(APPEND body "const std::string_view kSchema_${name} = R\"xsd(${xsd})xsd\";\n")
endforeach()
string(APPEND body "}  // namespace scc::io::detail\n")
file(WRITE "${OUT}.tmp" "${body}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
file(REMOVE "${OUT}.tmp")
