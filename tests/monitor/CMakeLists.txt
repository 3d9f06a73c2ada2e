# The live monitor (scc run --monitor), breakpoints (--break) and the replay (scc monitor): the feed's sampling
# (GoogleTest), the server over HTTP as a page reads it (Python), and the page itself in a
# headless chromium (playwright-core; skipped without chromium, node and npm).
add_executable(scc_monitor_tests MonitorFeedTest.cpp ConditionsJsonTest.cpp)
target_link_libraries(scc_monitor_tests PRIVATE scc_monitor nlohmann_json::nlohmann_json GTest::gtest_main)
scc_warnings(scc_monitor_tests)
gtest_discover_tests(scc_monitor_tests PROPERTIES LABELS "monitor;unit")

set(monitor_group ${CMAKE_CURRENT_SOURCE_DIR}/data/MonitorTests/source/MonitorTests/statecharts/MonitorGroup/MonitorGroup.scgxml)
add_test(NAME monitor.http
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/monitor-http.py
                 $<TARGET_FILE:scc> ${monitor_group} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(monitor.http PROPERTIES LABELS monitor TIMEOUT 90)
# A remote state followed into its offerer (another process).
add_test(NAME monitor.remote
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/monitor-remote.py $<TARGET_FILE:scc>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/MonitorTests/source/MonitorTests/statecharts/MonitorCallerGroup/MonitorCallerGroup.scgxml)
set_tests_properties(monitor.remote PROPERTIES LABELS monitor TIMEOUT 90)
add_test(NAME monitor.browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run-browser-test.sh
                 $<TARGET_FILE:scc> ${monitor_group} ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(monitor.browser PROPERTIES LABELS monitor TIMEOUT 240 SKIP_RETURN_CODE 77)
# scc run --break through a pty: pause, step, go on, paused time not counted, SIGINT while paused,
# and on a simulated robot (the simulation stands still; "none" in a build without it).
if(SCC_WITH_SIM)
  set(monitor_robot ${PROJECT_SOURCE_DIR}/examples/robots/youbot.urdf)
else()
  set(monitor_robot none)
endif()
add_test(NAME monitor.break-terminal
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/break-terminal.py $<TARGET_FILE:scc> ${monitor_group}
                 ${monitor_robot})
set_tests_properties(monitor.break-terminal PROPERTIES LABELS monitor TIMEOUT 90)
# The conditions panel (monitor.http, monitor.browser) on a simulated robot: the scene that
# pushes the cube, or none in a build without the simulation (those parts are skipped).
if(SCC_WITH_SIM)
  set(monitor_scene ${CMAKE_CURRENT_SOURCE_DIR}/data/cube-push.scene.json)
else()
  set(monitor_scene none)
endif()
set_tests_properties(monitor.http monitor.browser PROPERTIES ENVIRONMENT "SCC_MONITOR_SCENE=${monitor_scene}")
