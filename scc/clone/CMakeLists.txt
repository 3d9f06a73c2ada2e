scc_library(scc_clone
  SOURCES ClonePlan.cpp ConfigurationKeys.cpp GroupCloner.cpp Uuid.cpp PlanText.cpp CloneWriter.cpp
          ProfilesFile.cpp
  PUBLIC_DEPS scc_resolve)
