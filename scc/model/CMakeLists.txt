scc_library(scc_model
  SOURCES ConditionExpression.cpp Conversion.cpp Group.cpp ParameterMapping.cpp ProfileTree.cpp ProxyCatalog.cpp State.cpp StateSignature.cpp Substate.cpp Type.cpp Value.cpp
  PUBLIC_DEPS scc_support)
