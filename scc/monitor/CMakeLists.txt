# scc_monitor: the live view of a run (scc run --monitor) and the replay of a trace (scc monitor):
# a trace tap that samples, the chart and the installed conditions as JSON, and a small web server
# (cpp-httplib, Debian's libcpp-httplib-dev) serving one page built into the binary.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
set(page_cpp ${CMAKE_CURRENT_BINARY_DIR}/MonitorPageText.cpp)
add_custom_command(
  OUTPUT ${page_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/page/monitor.html -DOUT=${page_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/Embed.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/monitor.html ${CMAKE_CURRENT_SOURCE_DIR}/Embed.cmake
  COMMENT "Embedding the monitor's page")
scc_library(scc_monitor
  SOURCES MonitorFeed.cpp ChartJson.cpp ConditionsJson.cpp MonitorServer.cpp ${page_cpp}
  PUBLIC_DEPS scc_runtime scc_resolve
  PRIVATE_DEPS PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
