# Turns page/monitor.html into a C++ source, so that the page is served from the binary.
# Usage: cmake -DIN=page/monitor.html -DOUT=MonitorPageText.cpp -P Embed.cmake
file(READ "${IN}" page)
string(FIND "${page}" ")page\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw string's delimiter )page\"")
endif()
set(body "// Generated from scc/monitor/page/monitor.html by scc/monitor/Embed.cmake. Do not edit.\n")
string(APPEND body "#include \"scc/monitor/MonitorPage.h\"\n\nnamespace scc::monitor {\n\n")
string(APPEND body "std::string_view pageHtml() {\n  static constexpr std::string_view kPage = R\"page(${page})page\";\n  return kPage;\n}\n\n}  // namespace scc::monitor\n")
file(WRITE "${OUT}.tmp" "${body}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
file(REMOVE "${OUT}.tmp")
