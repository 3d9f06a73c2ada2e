add_subdirectory(runtime)
# The remote bench uses the test package and plugin of tests/ice.
if(SCC_BUILD_TESTS)
  add_subdirectory(remote)
endif()
