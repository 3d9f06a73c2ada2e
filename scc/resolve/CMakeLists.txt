scc_library(scc_resolve
  SOURCES PackagePath.cpp Resolver.cpp Workspace.cpp
  PUBLIC_DEPS scc_io
  PRIVATE_DEPS Threads::Threads)
