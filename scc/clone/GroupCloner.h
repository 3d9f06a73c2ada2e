#pragma once
// The clones of the planned groups, as files to write: the group file and the state files
// written from the rewritten model (so that only the renamed names, the uuids and the
// references differ from the originals), and every other file of the group folder, of which
// the C++ files still have to be rewritten (scc/tooling) before they are written.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scc/clone/ClonePlan.h"
#include "scc/clone/Uuid.h"

namespace scc::clone {

struct CloneDestination {
  // --into: the package folder the clones go to (<into>/source/<Package>/statecharts/<Group>);
  // without it each clone goes beside its original, in the original's package.
  std::optional<std::filesystem::path> intoPackage;
};

enum class FileKind { Xml, Code, Copy };

struct OutputFile {
  FileKind kind = FileKind::Copy;
  std::filesystem::path path;    // where the clone is written
  std::filesystem::path source;  // the original (empty for none)
  std::string contents;          // Xml: the new text; Code, Copy: filled by the caller
};

struct ClonedGroup {
  const PlannedGroup* planned = nullptr;
  std::filesystem::path dir;   // the clone's group folder
  std::filesystem::path root;  // nothing of this clone is written outside it
  model::Group group;          // the clone (states are the rewritten copies)
  std::vector<OutputFile> files;
};

// True for the extensions of C++ user code (.h .hpp .cpp .cc ...).
bool isCppFile(const std::filesystem::path& path);

// The package name a clone gets in `packageDir`: the folder name of <into>/source/<Name>/ when
// there is exactly one, else the package folder's own name.
std::string packageNameOf(const std::filesystem::path& packageDir);

// The file name a group's file gets in its clone: names that begin with the group's name
// (HandGroupRemoteStateOfferer.h) begin with the new name; a state's files keep their names.
std::string clonedFileName(const model::Group& original, const std::string& newName,
                           const std::string& fileName);

// Builds the clones of every group the plan clones. Problems (a reused clone without a state
// the clones need, ...) are reported; the result is then incomplete and must not be written.
std::vector<ClonedGroup> cloneGroups(const resolve::Workspace& ws, const ClonePlan& plan,
                                     const CloneDestination& destination, UuidSource& uuids,
                                     DiagnosticEngine& diags);

}  // namespace scc::clone
