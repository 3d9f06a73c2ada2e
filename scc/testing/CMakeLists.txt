# scc_testing: scc test's work. Reading test files and checking them against their groups,
# running each test as a `scc run` child in its own process group, judging its result and
# trace, and the JUnit report. The programs of tools/ print what it finds.
scc_library(scc_testing
  SOURCES TestFiles.cpp PrepareTests.cpp TestChecks.cpp ChartStates.cpp
          ChildProcess.cpp TestRunner.cpp RunRecord.cpp ValueMatch.cpp Verdict.cpp JUnitReport.cpp
  PUBLIC_DEPS scc_resolve scc_json
  PRIVATE_DEPS LibXml2::LibXml2 nlohmann_json::nlohmann_json)
