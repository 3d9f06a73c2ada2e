scc_library(scc_gen
  SOURCES CppNames.cpp GroupGenerator.cpp GeneratedOutput.cpp Templates.cpp
  PUBLIC_DEPS scc_resolve)
target_compile_definitions(scc_gen PRIVATE SCC_SOURCE_TEMPLATES_DIR="${PROJECT_SOURCE_DIR}/templates")
