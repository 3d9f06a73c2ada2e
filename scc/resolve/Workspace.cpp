#include "scc/resolve/Workspace.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <set>
#include <system_error>

#include "scc/io/XmlReader.h"
#include "scc/support/Files.h"
#include "scc/support/ParallelFor.h"
#include "scc/support/Text.h"

namespace scc::resolve {
namespace fs = std::filesystem;

fs::path packageRootOf(const fs::path& groupFile) {
  // Decided on the absolute path ("Group.scgxml" given inside its folder has a package too),
  // returned in the form it was given, so that diagnostics name paths as the user wrote them.
  std::error_code ec;
  fs::path dir = fs::absolute(groupFile, ec).lexically_normal().parent_path();
  fs::path root = dir;
  // .../<Package>/source/<Package>/statecharts/<Group>
  fs::path statecharts = dir.parent_path();
  fs::path inner = statecharts.parent_path();
  fs::path source = inner.parent_path();
  if (statecharts.filename() == "statecharts" && source.filename() == "source" &&
      source.parent_path().filename() == inner.filename()) {
    root = source.parent_path();
  }
  if (groupFile.is_absolute()) return root;
  fs::path relative = root.lexically_relative(fs::current_path(ec));
  return relative.empty() ? fs::path(".") : relative;
}

void Workspace::addSearchRoot(const fs::path& root) {
  fs::path normal = root.lexically_normal();
  if (std::find(roots_.begin(), roots_.end(), normal) == roots_.end()) roots_.push_back(normal);
}

void Workspace::scan(const fs::path& root, std::vector<fs::path>& groupFiles,
                     std::vector<fs::path>& profileFiles) {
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
  auto it =
      fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path& p = it->path();
    std::string name = p.filename().string();
    std::error_code typeEc;
    if (it->is_directory(typeEc)) {
      // Hidden folders (.git, .cache) and build trees hold no groups of their own.
      if (!name.empty() && name[0] == '.') it.disable_recursion_pending();
      if (fs::exists(p / "CMakeCache.txt", typeEc)) it.disable_recursion_pending();
      // A folder that cannot be listed may hold groups: say so instead of skipping it (the
      // iterator's skip_permission_denied would skip it silently). access() asks the kernel
      // without opening the folder a second time.
      if (it.recursion_pending() && ::access(p.c_str(), R_OK | X_OK) != 0) {
        diags_.report(Rule::IoUnreadable, SourceLoc{sources_.addPath(p.string()), 0, 0, 0},
                      "cannot read folder '" + p.string() + "': " + std::strerror(errno) +
                          "; the groups in it are not checked");
        it.disable_recursion_pending();
      }
      continue;
    }
    bool group = p.extension() == ".scgxml";
    bool profiles = startsWith(name, "StatechartProfiles-") && p.extension() == ".xml";
    if (!group && !profiles) continue;
    if (it->is_symlink(typeEc) && !resolvesInside(root, p)) {
      diags_.report(Rule::IoUnreadable, SourceLoc{sources_.addPath(p.string()), 0, 0, 0},
                    "'" + p.string() + "' is a symbolic link to a file outside '" + root.string() +
                        "'; it is not read");
      continue;
    }
    (group ? groupFiles : profileFiles).push_back(p);
  }
}

void Workspace::load() {
  std::vector<fs::path> groupFiles;
  std::vector<fs::path> profileFiles;
  for (const fs::path& root : roots_)
    scan(root, groupFiles, profileFiles);
  for (const auto& [p, text] : memoryFiles_) {
    if (p.extension() == ".scgxml") groupFiles.push_back(p);
    if (startsWith(p.filename().string(), "StatechartProfiles-") && p.extension() == ".xml")
      profileFiles.push_back(p);
  }

  // The same file reached through two roots is one group.
  std::set<fs::path> seen;
  auto firstTime = [&](const fs::path& p) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(p, ec);
    return seen.insert(ec ? p : canonical).second;
  };
  for (const fs::path& p : profileFiles) {
    if (!firstTime(p)) continue;
    if (auto file = loadFile(p, diags_, {}, nullptr))
      io::readProfiles(*file, sources_, diags_, profiles_);
  }
  std::vector<fs::path> toLoad;
  for (const fs::path& p : groupFiles) {
    if (firstTime(p)) toLoad.push_back(p);
  }
  loadGroups(toLoad);
  groupFiles_ = std::move(groupFiles);
}

unsigned Workspace::loadThreads() const {
  if (loadThreads_ != 0) return loadThreads_;
  if (const char* e = std::getenv("SCC_EXPERIMENT_THREADS"))
    return static_cast<unsigned>(std::atoi(e));  // EXPERIMENT
  return defaultThreads(8);
}

// The diagnostics one job reported: a range of its worker's engine.
struct DiagRange {
  DiagnosticEngine* engine = nullptr;
  std::size_t first = 0;
  std::size_t last = 0;
};

struct Workspace::StateJob {
  model::StateEntry* entry = nullptr;
  fs::path path;
  bool missing = false;
  std::optional<FileId> file;
  std::shared_ptr<model::State> state;
  DiagRange diags;
};

struct Workspace::GroupJob {
  enum class Step { Skip, Outside, OutsideByLink, Load };
  struct EntryStep {
    Step step = Step::Skip;
    std::size_t job = 0;  // Load: the index in the state jobs
  };
  fs::path path;
  std::unique_ptr<model::Group> group;
  DiagRange diags;
  std::vector<EntryStep> steps;  // one per entry of group->states
  std::set<std::string> listed;
};

// Reading, parsing, schema-validating and building each file is independent of every other
// file, so it runs on several threads: first all group files, then all the state files they
// list. Each worker reports into a DiagnosticEngine of its own; the groups are then committed
// one after the other in the order of `files`, replaying each file's diagnostics where reading
// them one by one would have reported them, so the workspace and the diagnostics (including
// their order) are the same for any number of threads.
void Workspace::loadGroups(const std::vector<fs::path>& files) {
  if (files.empty()) return;
  const unsigned threads = loadThreads();
  io::prepareReaders();
  std::deque<DiagnosticEngine> threadDiags;
  for (unsigned i = 0; i < threads; ++i)
    threadDiags.emplace_back(sources_);
  auto recording = [&](DiagRange& range, unsigned worker, const auto& work) {
    DiagnosticEngine& d = threadDiags[worker];
    range.engine = &d;
    range.first = d.size();
    work(d);
    range.last = d.size();
  };

  std::vector<GroupJob> groupJobs(files.size());
  parallelFor(files.size(), threads, [&](std::size_t i, unsigned worker) {
    GroupJob& job = groupJobs[i];
    job.path = files[i];
    recording(job.diags, worker, [&](DiagnosticEngine& d) {
      if (auto file = loadFile(job.path, d, {}, nullptr))
        job.group = io::readGroup(*file, sources_, d);
    });
  });

  std::vector<StateJob> stateJobs;
  for (GroupJob& job : groupJobs) {
    if (job.group) planStates(job, stateJobs);
  }
  parallelFor(stateJobs.size(), threads, [&](std::size_t i, unsigned worker) {
    StateJob& job = stateJobs[i];
    recording(job.diags, worker, [&](DiagnosticEngine& d) {
      // A missing file is reported by the check (SCC1001), with suggestions.
      job.file =
          loadFile(job.path, d, sources_.attributeLoc(job.entry->loc, "filename"), &job.missing);
      if (job.file) job.state = io::readState(*job.file, sources_, d);
    });
  });

  for (GroupJob& job : groupJobs)
    commitGroup(job, stateJobs);
}

namespace {
// The same as staysInside() after symbolic links: a state file that is a link, or a path through
// a linked folder, must resolve into the group's folder. Only links cost a realpath; a plain
// file beside the group file needs one lstat.
bool stateFileResolvesInside(const fs::path& groupDir, const std::string& filename) {
  fs::path relative(filename);
  std::error_code ec;
  if (!relative.has_parent_path() && !fs::is_symlink(groupDir / relative, ec)) return true;
  return resolvesInside(groupDir, groupDir / relative);
}
}  // namespace

// Decides for each entry of the group whether its file is read.
void Workspace::planStates(GroupJob& job, std::vector<StateJob>& stateJobs) {
  model::Group& group = *job.group;
  job.steps.reserve(group.states.size());
  for (model::StateEntry& entry : group.states) {
    // A file listed twice is read once: a second copy of the state would clash with the first
    // (same uuid, same name) and hide the real mistake, the duplicate entry (SCC1007).
    if (!job.listed.insert(fs::path(entry.filename).lexically_normal().string()).second) {
      job.steps.push_back({GroupJob::Step::Skip});
      continue;
    }
    // A group's states live in its folder (scc-format(5), "Group file"). A path that leaves it is
    // never read: a group file from elsewhere must not make scc read, and quote, any file on the
    // machine.
    if (!staysInside(entry.filename)) {
      job.steps.push_back({GroupJob::Step::Outside});
      continue;
    }
    if (!stateFileResolvesInside(group.dir, entry.filename)) {
      job.steps.push_back({GroupJob::Step::OutsideByLink});
      continue;
    }
    job.steps.push_back({GroupJob::Step::Load, stateJobs.size()});
    StateJob& s = stateJobs.emplace_back();
    s.entry = &entry;
    s.path = group.dir / entry.filename;
  }
}

void Workspace::commitGroup(GroupJob& job, std::vector<StateJob>& stateJobs) {
  auto replay = [&](const DiagRange& range) {
    if (range.engine != nullptr) diags_.takeFrom(*range.engine, range.first, range.last);
  };
  replay(job.diags);
  if (!job.group) {
    failedGroupNames_.push_back(job.path.stem().string());
    return;
  }
  model::Group& group = *job.group;
  bool unreadable = false;
  for (std::size_t k = 0; k < group.states.size(); ++k) {
    model::StateEntry& entry = group.states[k];
    const GroupJob::EntryStep& step = job.steps[k];
    if (step.step == GroupJob::Step::Skip) continue;
    if (step.step == GroupJob::Step::Outside || step.step == GroupJob::Step::OutsideByLink) {
      unreadable = true;
      bool link = step.step == GroupJob::Step::OutsideByLink;
      diags_
          .report(Rule::GroupStateOutside, sources_.attributeLoc(entry.loc, "filename"),
                  "group '" + group.name + "' lists state file '" + entry.filename +
                      "', which is outside the group's folder; it is not read")
          .note(link ? "it is a symbolic link, or a path through one, that resolves outside the "
                       "group's "
                       "folder; replace it with the file itself"
                     : "state files are named relative to the group file and lie in its folder "
                       "(scc-format(5))");
      continue;
    }
    StateJob& s = stateJobs[step.job];
    replay(s.diags);
    if (s.missing || !s.file) {
      unreadable = true;
      continue;
    }
    entry.file = *s.file;
    entry.state = std::move(s.state);
    if (!entry.state) unreadable = true;
  }
  if (unreadable) groupsWithUnreadableStates_.push_back(&group);
  findOrphans(group, job.listed);

  std::unique_ptr<model::Group> owned = std::move(job.group);
  if (const model::Group* first = findGroup(owned->name)) {
    diags_
        .report(Rule::GroupDuplicate, sources_.attributeLoc(owned->loc, "name"),
                "group '" + owned->name +
                    "' is defined twice on the package path; group names must be unique")
        .note(sources_.attributeLoc(first->loc, "name"), "the other definition is here");
    duplicates_.push_back(std::move(owned));
    return;
  }
  const model::Group* g = owned.get();
  byName_.emplace(owned->name, g);
  groups_.push_back(std::move(owned));
  for (const model::StateEntry& e : g->states) {
    if (e.state) byUuid_.emplace(e.state->uuid, StateRef{g, &e});
  }
}

// Unlisted state files beside the group file.
void Workspace::findOrphans(model::Group& group, const std::set<std::string>& listed) {
  std::error_code ec;
  std::vector<fs::path> candidates;
  for (const auto& item : fs::directory_iterator(group.dir, ec)) {
    const fs::path& p = item.path();
    if (p.extension() == ".xml" && item.is_regular_file(ec) &&
        !listed.contains(p.filename().string()) &&
        (!item.is_symlink(ec) || resolvesInside(group.dir, p))) {
      candidates.push_back(p);
    }
  }
  for (const auto& [p, text] : memoryFiles_) {
    if (p.parent_path() == group.dir.lexically_normal() && p.extension() == ".xml" &&
        !listed.contains(p.filename().string())) {
      candidates.push_back(p);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const fs::path& p : candidates) {
    auto file = loadFile(p, diags_, {}, nullptr);
    if (file && io::rootElementName(*file, sources_) == "State")
      orphans_.push_back({&group, *file});
  }
}

std::optional<FileId> Workspace::loadFile(const fs::path& path, DiagnosticEngine& diags,
                                          SourceLoc from, bool* missing) const {
  if (!memoryFiles_.empty()) {
    auto it = memoryFiles_.find(path.lexically_normal());
    if (it != memoryFiles_.end()) {
      if (missing != nullptr) *missing = false;
      return sources_.addFile(path.string(), it->second);
    }
  }
  return missing != nullptr ? io::loadFile(path, sources_, diags, from, *missing)
                            : io::loadFile(path, sources_, diags, from);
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
  return groupsUnder(std::vector<fs::path>{path}).front();
}

std::vector<std::vector<const model::Group*>> Workspace::groupsUnder(
    const std::vector<fs::path>& paths) const {
  std::error_code ec;
  std::vector<fs::path> files;
  files.reserve(groups_.size());
  for (const auto& g : groups_)
    files.push_back(fs::weakly_canonical(g->file, ec));
  std::vector<std::vector<const model::Group*>> out;
  for (const fs::path& path : paths) {
    fs::path base = fs::weakly_canonical(path, ec);
    std::vector<const model::Group*>& under = out.emplace_back();
    for (std::size_t k = 0; k < groups_.size(); ++k) {
      auto [b, f] = std::mismatch(base.begin(), base.end(), files[k].begin(), files[k].end());
      if (b == base.end()) under.push_back(groups_[k].get());
    }
  }
  return out;
}

std::vector<StateRef> Workspace::statesWithUuid(std::string_view uuid) const {
  std::vector<StateRef> out;
  auto [begin, end] = byUuid_.equal_range(uuid);
  for (auto it = begin; it != end; ++it)
    out.push_back(it->second);
  return out;
}

StateRef Workspace::stateInGroup(const model::Group& group, std::string_view uuid) const {
  const model::StateEntry* e = group.findStateByUuid(uuid);
  return e != nullptr ? StateRef{&group, e} : StateRef{};
}

bool Workspace::groupFailedToLoad(std::string_view name) const {
  return std::find(failedGroupNames_.begin(), failedGroupNames_.end(), name) !=
         failedGroupNames_.end();
}

bool Workspace::hasUnreadableStates(const model::Group& group) const {
  return std::find(groupsWithUnreadableStates_.begin(), groupsWithUnreadableStates_.end(),
                   &group) != groupsWithUnreadableStates_.end();
}

}  // namespace scc::resolve
