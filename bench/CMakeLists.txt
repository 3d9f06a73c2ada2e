add_subdirectory(runtime)
if(SCC_WITH_SIM)
  add_subdirectory(sim)
endif()
# The remote bench uses the test package and plugin of tests/ice.
if(SCC_BUILD_TESTS)
  add_subdirectory(remote)
endif()
