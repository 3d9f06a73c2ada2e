// scc dot: a picture of one state of a group, as Graphviz DOT (scc/dot/DotWriter.h) and, with
// --svg, rendered by Graphviz (scc/dot/Render.h). The group is loaded and checked as scc run
// does; errors stop it before anything is drawn.
#include <filesystem>
#include <iostream>

#include "scc/dot/ChartTree.h"
#include "scc/dot/DotWriter.h"
#include "scc/dot/EditorLayout.h"
#include "scc/dot/Render.h"
#include "scc/launch/TopGroup.h"
#include "scc/support/Files.h"
#include "scc/support/Text.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace fs = std::filesystem;

namespace {

int usageError(const std::string& message) {
  std::cerr << "scc dot: " << message << '\n';
  return kExitUsage;
}

// Writes `text` to `path` through replaceFile: the old file or the whole new one, never half.
bool writeOutput(const std::string& path, const std::string& text, std::string& error) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(path, ec))) {
    error = "'" + path + "' is a folder; name the file to write";
    return false;
  }
  fs::path target(path);
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(dir, ec)) {
    error = "cannot write '" + path + "': no folder '" + dir.string() + "'";
    return false;
  }
  return replaceFile(target, text, std::nullopt, error);
}

std::vector<std::string> stateNames(const model::Group& group) {
  std::vector<std::string> names;
  for (const model::StateEntry& e : group.states) {
    if (e.state) names.push_back(e.state->name);
  }
  return names;
}

std::string statesSentence(const std::vector<std::string>& names) {
  return names.empty() ? "it has no states" : "its states are " + quotedList(names);
}

}  // namespace

int runDot(const DotOptions& options) {
  Session session(options.diagnostics);
  launch::TopGroupRequest request{.who = "scc dot",
                                  .groupFile = options.groupFile,
                                  .paths = options.paths,
                                  .loadPlugins = false};
  launch::TopGroup loaded;
  if (auto failure = launch::loadTopGroup(
          session.workspace, request, [&] { return session.finish() == kExitOk; }, loaded)) {
    return failure->message.empty() ? failure->status : usageError(failure->message);
  }
  const model::Group& group = *loaded.group;

  // The state: the one named, else the first public one in the group file.
  const model::State* state = nullptr;
  std::vector<std::string> names = stateNames(group);
  if (options.state) {
    const model::StateEntry* entry = group.findStateByName(*options.state);
    if (entry == nullptr || !entry->state) {
      return usageError("group '" + group.name + "' has no state '" + *options.state + "'" +
                        didYouMean(*options.state, names) + "; " + statesSentence(names));
    }
    state = entry->state.get();
  } else {
    for (const model::StateEntry& e : group.states) {
      if (e.state && e.visibility() == model::Visibility::Public) {
        state = e.state.get();
        break;
      }
    }
    if (state == nullptr) {
      return usageError("group '" + group.name +
                        "' has no public state to draw; name the STATE: " + statesSentence(names));
    }
  }

  dot::ChartTree tree = dot::buildChartTree(session.workspace, group, *state);
  dot::DotOptions dotOptions;
  dotOptions.params = options.params;
  std::string missing = dot::missingEditorLayout(tree.top);
  if (options.layout == "editor") {
    if (!missing.empty()) {
      return usageError("--layout editor: substate " + missing +
                        " has no left, top and boundingSquareSize (the editor's layout); use "
                        "--layout graphviz");
    }
    dotOptions.layout = dot::Layout::Editor;
  } else if (options.layout == "graphviz") {
    dotOptions.layout = dot::Layout::Graphviz;
  } else {
    dotOptions.layout =
        missing.empty() && !tree.top.nodes.empty() ? dot::Layout::Editor : dot::Layout::Graphviz;
  }
  std::string text = dot::writeDot(tree, dotOptions);

  std::string error;
  bool toStdout = options.output ? *options.output == "-" : !options.svg.has_value();
  if (toStdout) {
    std::cout << text << std::flush;
    if (!std::cout) return usageError("cannot write the DOT to standard output");
  } else if (options.output && !writeOutput(*options.output, text, error)) {
    return usageError(error);
  }

  if (options.svg) {
    std::vector<std::string> command = dot::svgCommand(dotOptions.layout);
    dot::RenderResult rendered = dot::render(command, text);
    switch (rendered.status) {
      case dot::RenderResult::Status::NotInstalled:
        return usageError("cannot render " + *options.svg + ": Graphviz's '" + command.front() +
                          "' is not installed (not found on PATH); install it with: apt-get "
                          "install graphviz");
      case dot::RenderResult::Status::Failed:
        std::cerr << "scc dot: cannot render " << *options.svg << ": " << rendered.message << '\n';
        return kExitInternal;
      case dot::RenderResult::Status::Ok:
        break;
    }
    if (*options.svg == "-") {
      std::cout << rendered.output << std::flush;
      if (!std::cout) return usageError("cannot write the SVG to standard output");
    } else if (!writeOutput(*options.svg, rendered.output, error)) {
      return usageError(error);
    }
  }
  return kExitOk;
}

}  // namespace scc::tools
