# scc_json: the ArmarX JSON encodings of parameter values (nlohmann-json). The XML reader does
# not need it and the runtime does, so it is a library of its own: a user's plugin links it
# without libxml2.
scc_library(scc_json
  SOURCES ValueCodec.cpp ValueCheck.cpp
  PUBLIC_DEPS scc_model
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
