# The C++ user code of groups, as scc clone and scc lint meet it: the flags it compiles under,
# the loading of libscc_tooling.so (Clang; dlopen'd on first use, never linked), and clone's
# rewriting of it. The Clang side is in scc/tooling.
scc_library(scc_usercode
  SOURCES CloneCode.cpp CompileFlags.cpp ToolingLoader.cpp
  PUBLIC_DEPS scc_gen scc_clone
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
get_target_property(scc_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET scc_eigen_include 0 scc_eigen_include)
target_compile_definitions(scc_usercode PRIVATE SCC_SOURCE_INCLUDE_DIR="${PROJECT_SOURCE_DIR}"
                                                SCC_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
                                                SCC_EIGEN_INCLUDE_DIR="${scc_eigen_include}")
if(SCC_WITH_TOOLING)
  target_compile_definitions(scc_usercode PRIVATE SCC_TOOLING_BUILD_PATH="$<TARGET_FILE:scc_tooling>")
else()
  target_compile_definitions(scc_usercode PRIVATE SCC_TOOLING_BUILD_PATH="")
endif()
