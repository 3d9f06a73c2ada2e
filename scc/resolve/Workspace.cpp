#include "scc/resolve/Workspace.h"

#include <algorithm>
#include <set>

#include "scc/io/XmlReader.h"
#include "scc/support/Files.h"
#include "scc/support/Text.h"

namespace scc::resolve {
namespace fs = std::filesystem;

fs::path packageRootOf(const fs::path& groupFile) {
  fs::path dir = groupFile.parent_path();
  // .../<Package>/source/<Package>/statecharts/<Group>
  fs::path statecharts = dir.parent_path();
  fs::path inner = statecharts.parent_path();
  fs::path source = inner.parent_path();
  if (statecharts.filename() == "statecharts" && source.filename() == "source" &&
      source.parent_path().filename() == inner.filename()) {
    return source.parent_path();
  }
  return dir.empty() ? fs::path(".") : dir;
}

void Workspace::addSearchRoot(const fs::path& root) {
  fs::path normal = root.lexically_normal();
  if (std::find(roots_.begin(), roots_.end(), normal) == roots_.end()) roots_.push_back(normal);
}

void Workspace::scan(const fs::path& root, std::vector<fs::path>& groupFiles, std::vector<fs::path>& profileFiles) {
  // Earlier roots take precedence (like PATH); within a root the order is sorted, so that
  // results never depend on the order the file system lists folders in.
  std::size_t firstGroup = groupFiles.size();
  std::size_t firstProfile = profileFiles.size();
  scanUnsorted(root, groupFiles, profileFiles);
  std::sort(groupFiles.begin() + static_cast<std::ptrdiff_t>(firstGroup), groupFiles.end());
  std::sort(profileFiles.begin() + static_cast<std::ptrdiff_t>(firstProfile), profileFiles.end());
}

void Workspace::scanUnsorted(const fs::path& root, std::vector<fs::path>& groupFiles,
                             std::vector<fs::path>& profileFiles) {
  std::error_code ec;
  if (fs::is_regular_file(root, ec)) {
    if (root.extension() == ".scgxml") groupFiles.push_back(root);
    return;
  }
  if (!fs::is_directory(root, ec)) {
    diags_.report(Rule::IoUnreadable, SourceLoc{sources_.addPath(root.string()), 0, 0, 0},
                  "package path entry '" + root.string() + "' is not a folder or a group file");
    return;
  }
  auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path& p = it->path();
    std::string name = p.filename().string();
    std::error_code typeEc;
    if (it->is_directory(typeEc)) {
      // Hidden folders (.git, .cache) and build trees hold no groups of their own.
      if (!name.empty() && name[0] == '.') it.disable_recursion_pending();
      if (fs::exists(p / "CMakeCache.txt", typeEc)) it.disable_recursion_pending();
      continue;
    }
    if (p.extension() == ".scgxml") {
      groupFiles.push_back(p);
    } else if (startsWith(name, "StatechartProfiles-") && p.extension() == ".xml") {
      profileFiles.push_back(p);
    }
  }
}

void Workspace::load() {
  std::vector<fs::path> groupFiles;
  std::vector<fs::path> profileFiles;
  for (const fs::path& root : roots_) scan(root, groupFiles, profileFiles);

  // The same file reached through two roots is one group.
  std::set<fs::path> seen;
  auto firstTime = [&](const fs::path& p) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(p, ec);
    return seen.insert(ec ? p : canonical).second;
  };
  for (const fs::path& p : profileFiles) {
    if (!firstTime(p)) continue;
    if (auto file = io::loadFile(p, sources_, diags_)) io::readProfiles(*file, sources_, diags_, profiles_);
  }
  for (const fs::path& p : groupFiles) {
    if (firstTime(p)) loadGroup(p);
  }
  groupFiles_ = std::move(groupFiles);
}

void Workspace::loadGroup(const fs::path& path) {
  auto file = io::loadFile(path, sources_, diags_);
  std::unique_ptr<model::Group> group = file ? io::readGroup(*file, sources_, diags_) : nullptr;
  if (!group) {
    failedGroupNames_.push_back(path.stem().string());
    return;
  }
  loadStates(*group);
  if (const model::Group* first = findGroup(group->name)) {
    diags_.report(Rule::GroupDuplicate, sources_.attributeLoc(group->loc, "name"),
                  "group '" + group->name + "' is defined twice on the package path; group names must be unique")
        .note(sources_.attributeLoc(first->loc, "name"), "the other definition is here");
    duplicates_.push_back(std::move(group));
    return;
  }
  const model::Group* g = group.get();
  byName_.emplace(group->name, g);
  groups_.push_back(std::move(group));
  for (const model::StateEntry& e : g->states) {
    if (e.state) byUuid_.emplace(e.state->uuid, StateRef{g, &e});
  }
}

void Workspace::loadStates(model::Group& group) {
  std::set<std::string> listed;
  bool unreadable = false;
  for (model::StateEntry& entry : group.states) {
    fs::path statePath = group.dir / entry.filename;
    // A file listed twice is read once: a second copy of the state would clash with the first
    // (same uuid, same name) and hide the real mistake, the duplicate entry (SCC1007).
    if (!listed.insert(fs::path(entry.filename).lexically_normal().string()).second) continue;
    // A group's states live in its folder (FORMAT.md). A path that leaves it is never read: a
    // group file from elsewhere must not make scc read, and quote, any file on the machine.
    if (!staysInside(entry.filename)) {
      unreadable = true;
      diags_
          .report(Rule::GroupStateOutside, sources_.attributeLoc(entry.loc, "filename"),
                  "group '" + group.name + "' lists state file '" + entry.filename +
                      "', which is outside the group's folder; it is not read")
          .note("state files are named relative to the group file and lie in its folder "
                "(FORMAT.md)");
      continue;
    }
    if (isMissing(statePath)) {
      unreadable = true;
      continue;  // reported by the check (SCC1001), with suggestions
    }
    auto file = io::loadFile(statePath, sources_, diags_, sources_.attributeLoc(entry.loc, "filename"));
    if (!file) {
      unreadable = true;
      continue;
    }
    entry.file = *file;
    entry.state = io::readState(*file, sources_, diags_);
    if (!entry.state) unreadable = true;
  }
  if (unreadable) groupsWithUnreadableStates_.push_back(&group);

  // Unlisted state files beside the group file.
  std::error_code ec;
  std::vector<fs::path> candidates;
  for (const auto& item : fs::directory_iterator(group.dir, ec)) {
    const fs::path& p = item.path();
    if (p.extension() == ".xml" && item.is_regular_file(ec) && !listed.contains(p.filename().string())) {
      candidates.push_back(p);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const fs::path& p : candidates) {
    std::string error;
    auto file = io::loadFile(p, sources_, diags_);
    if (file && io::rootElementName(*file, sources_) == "State") orphans_.push_back({&group, *file});
  }
}

const model::Group* Workspace::findGroup(std::string_view name) const {
  auto it = byName_.find(name);
  return it == byName_.end() ? nullptr : it->second;
}

const model::Group* Workspace::findGroupByOfferer(std::string_view proxyName) const {
  auto name = model::groupNameFromOfferer(proxyName);
  return name ? findGroup(*name) : nullptr;
}

std::vector<const model::Group*> Workspace::groupsUnder(const fs::path& path) const {
  std::error_code ec;
  fs::path base = fs::weakly_canonical(path, ec);
  std::vector<const model::Group*> out;
  for (const auto& g : groups_) {
    fs::path file = fs::weakly_canonical(g->file, ec);
    auto [b, f] = std::mismatch(base.begin(), base.end(), file.begin(), file.end());
    if (b == base.end()) out.push_back(g.get());
  }
  return out;
}

std::vector<StateRef> Workspace::statesWithUuid(std::string_view uuid) const {
  std::vector<StateRef> out;
  auto [begin, end] = byUuid_.equal_range(uuid);
  for (auto it = begin; it != end; ++it) out.push_back(it->second);
  return out;
}

StateRef Workspace::stateInGroup(const model::Group& group, std::string_view uuid) const {
  const model::StateEntry* e = group.findStateByUuid(uuid);
  return e != nullptr ? StateRef{&group, e} : StateRef{};
}

bool Workspace::groupFailedToLoad(std::string_view name) const {
  return std::find(failedGroupNames_.begin(), failedGroupNames_.end(), name) != failedGroupNames_.end();
}

bool Workspace::hasUnreadableStates(const model::Group& group) const {
  return std::find(groupsWithUnreadableStates_.begin(), groupsWithUnreadableStates_.end(), &group) !=
         groupsWithUnreadableStates_.end();
}

}  // namespace scc::resolve
