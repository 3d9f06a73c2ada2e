scc_library(scc_support
  SOURCES DiagnosticEngine.cpp DiagnosticPrinter.cpp Files.cpp OutputFolder.cpp Paths.cpp Rule.cpp SourceManager.cpp TempFolder.cpp Text.cpp
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(scc_support PRIVATE SCC_SOURCE_PACKAGES_DIR="${SCC_SOURCE_PACKAGES_DIR}")
