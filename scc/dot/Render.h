#pragma once
// Rendering DOT with Graphviz (scc dot --svg): the program (dot, or neato -n for the editor's
// layout) runs as a child through posix_spawnp, found on PATH, with no shell; the DOT goes to
// its standard input, its standard output is collected, its standard error is passed on.
#include <string>
#include <vector>

#include "scc/dot/DotWriter.h"

namespace scc::dot {

struct RenderResult {
  enum class Status { Ok, NotInstalled, Failed };
  Status status = Status::Failed;
  std::string output;   // the program's standard output (the SVG)
  std::string message;  // why it failed: "dot -Tsvg exited with status 1"
};

// The command line that draws `layout` as SVG: {"dot", "-Tsvg"} or {"neato", "-n", "-Tsvg"}.
std::vector<std::string> svgCommand(Layout layout);

// Runs `command` (command[0] is looked up on PATH) with `input` on its standard input.
RenderResult render(const std::vector<std::string>& command, const std::string& input);

}  // namespace scc::dot
