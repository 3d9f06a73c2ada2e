scc_library(scc_resolve
  SOURCES ProxyCatalog.cpp Resolver.cpp Workspace.cpp
  PUBLIC_DEPS scc_io
  PRIVATE_DEPS Threads::Threads)
