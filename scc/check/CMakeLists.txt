scc_library(scc_check
  SOURCES Validator.cpp GroupRules.cpp ParameterRules.cpp SubstateRules.cpp TransitionRules.cpp
          MappingRules.cpp InputRules.cpp StructureRules.cpp ExtensionRules.cpp
  PUBLIC_DEPS scc_resolve scc_json)
