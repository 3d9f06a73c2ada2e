# scc_dot: scc dot's work. The picture's content (ChartTree), the editor's saved layout turned
# into Graphviz positions (EditorLayout), the DOT text (DotWriter), and Graphviz run as a child
# to render it (Render).
scc_library(scc_dot
  SOURCES ChartTree.cpp EditorLayout.cpp DotWriter.cpp Render.cpp
  PUBLIC_DEPS scc_resolve scc_json)
