#pragma once
// The package path as scc sees it: every statechart group found under the search roots, their
// states, and the profile tree of all profiles files. Groups are unique by name; remote states
// are resolved through it.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "scc/model/Group.h"
#include "scc/model/ProfileTree.h"
#include "scc/support/DiagnosticEngine.h"

namespace scc::resolve {

// A state file and the group that lists it.
struct StateRef {
  const model::Group* group = nullptr;
  const model::StateEntry* entry = nullptr;
  [[nodiscard]] const model::State* state() const {
    return entry != nullptr ? entry->state.get() : nullptr;
  }
};

// An XML file with a <State> root in a group folder that the group does not list.
struct OrphanFile {
  const model::Group* group;
  FileId file;
};

// The package folder that holds a group file: <Package> in
// <Package>/source/<Package>/statecharts/<Group>/<Group>.scgxml; the group's folder when the
// file is not in that layout. Used so that a group file brings its package's profiles along.
std::filesystem::path packageRootOf(const std::filesystem::path& groupFile);

class Workspace {
 public:
  Workspace(SourceManager& sources, DiagnosticEngine& diags) : sources_(sources), diags_(diags) {}
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  // Adds a folder (searched recursively) or a single .scgxml file to the package path.
  void addSearchRoot(const std::filesystem::path& root);
  // Scans the roots and reads every group, its state files and every profiles file. Reading
  // errors are reported; what could be read is kept. Group and state files are read on up to
  // loadThreads() threads; the result, including the order of the diagnostics, is the same as
  // reading them one after the other.
  void load();
  // A file load() reads from memory instead of the disk, as if it were at `path` (a group file
  // or a profiles file the scan finds, a state file a group lists, an unlisted file beside a
  // group file). For the fuzz targets (tests/fuzz), which cannot write a package per input.
  void addMemoryFile(const std::filesystem::path& path, std::string contents) {
    memoryFiles_.insert_or_assign(path.lexically_normal(), std::move(contents));
  }
  // Threads for load(): 0 (the default) = one per core, at most 8; 1 = the calling thread only.
  void setLoadThreads(unsigned threads) { loadThreads_ = threads; }
  [[nodiscard]] unsigned loadThreads() const;

  [[nodiscard]] const std::vector<std::filesystem::path>& searchRoots() const { return roots_; }
  [[nodiscard]] const std::vector<std::unique_ptr<model::Group>>& groups() const { return groups_; }
  [[nodiscard]] const model::Group* findGroup(std::string_view name) const;
  // The group behind a RemoteState's proxyName ("<Group>RemoteStateOfferer").
  [[nodiscard]] const model::Group* findGroupByOfferer(std::string_view proxyName) const;
  // Groups whose file lies under `path` (a folder) or is `path` (a group file).
  [[nodiscard]] std::vector<const model::Group*> groupsUnder(
      const std::filesystem::path& path) const;
  // The same for each of `paths`, resolving every group's file once (scc validate with 100 group
  // files resolved 100 x 100 paths, ~90k readlink calls).
  [[nodiscard]] std::vector<std::vector<const model::Group*>> groupsUnder(
      const std::vector<std::filesystem::path>& paths) const;
  // Every state on the package path with this uuid (normally one).
  [[nodiscard]] std::vector<StateRef> statesWithUuid(std::string_view uuid) const;
  [[nodiscard]] StateRef stateInGroup(const model::Group& group, std::string_view uuid) const;
  [[nodiscard]] const model::ProfileTree& profiles() const { return profiles_; }
  // Every *.scgxml file the scan found, whether or not it could be read.
  [[nodiscard]] const std::vector<std::filesystem::path>& groupFilesFound() const {
    return groupFiles_;
  }
  [[nodiscard]] const std::vector<OrphanFile>& orphans() const { return orphans_; }
  // Group names whose .scgxml could not be read (named after the file), so that references to
  // them can say so instead of "not found".
  [[nodiscard]] bool groupFailedToLoad(std::string_view name) const;
  // True if some state file listed by the group could not be read.
  [[nodiscard]] bool hasUnreadableStates(const model::Group& group) const;
  // Groups with the same name as an earlier one (reported; not indexed).
  [[nodiscard]] const std::vector<std::unique_ptr<model::Group>>& duplicateGroups() const {
    return duplicates_;
  }

  [[nodiscard]] SourceManager& sources() const { return sources_; }
  [[nodiscard]] DiagnosticEngine& diagnostics() const { return diags_; }

 private:
  void scan(const std::filesystem::path& root, std::vector<std::filesystem::path>& groupFiles,
            std::vector<std::filesystem::path>& profileFiles);
  void scanUnsorted(const std::filesystem::path& root,
                    std::vector<std::filesystem::path>& groupFiles,
                    std::vector<std::filesystem::path>& profileFiles);
  struct GroupJob;
  struct StateJob;
  void loadGroups(const std::vector<std::filesystem::path>& files);
  void planStates(GroupJob& job, std::vector<StateJob>& stateJobs);
  void commitGroup(GroupJob& job, std::vector<StateJob>& stateJobs);
  void findOrphans(model::Group& group, const std::set<std::string>& listed);
  // io::loadFile, or the memory file at `path` when there is one.
  std::optional<FileId> loadFile(const std::filesystem::path& path, DiagnosticEngine& diags,
                                 SourceLoc from, bool* missing) const;

  SourceManager& sources_;
  DiagnosticEngine& diags_;
  std::vector<std::filesystem::path> roots_;
  std::vector<std::filesystem::path> groupFiles_;
  std::vector<std::unique_ptr<model::Group>> groups_;
  std::vector<std::unique_ptr<model::Group>> duplicates_;
  std::map<std::string, const model::Group*, std::less<>> byName_;
  std::multimap<std::string, StateRef, std::less<>> byUuid_;
  std::vector<std::string> failedGroupNames_;
  std::vector<const model::Group*> groupsWithUnreadableStates_;
  std::vector<OrphanFile> orphans_;
  model::ProfileTree profiles_;
  unsigned loadThreads_ = 0;
  std::map<std::filesystem::path, std::string> memoryFiles_;
};

}  // namespace scc::resolve
