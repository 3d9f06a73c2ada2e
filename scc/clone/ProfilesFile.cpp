#include "scc/clone/ProfilesFile.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>

#include "scc/io/XmlReader.h"
#include "scc/io/XmlWriter.h"
#include "scc/support/Files.h"
#include "scc/support/Text.h"

namespace scc::clone {
namespace fs = std::filesystem;

namespace {

SourceLoc fileLoc(SourceManager& sources, const fs::path& path) {
  return {sources.addPath(path.string()), 0, 0, 0};
}

bool isProfilesFile(const fs::path& p) {
  return startsWith(p.filename().string(), "StatechartProfiles-") && p.extension() == ".xml";
}

// The profiles defined under `root` (a package folder or several), read on their own: problems
// in those files were reported when the package path was loaded.
void readProfilesUnder(const fs::path& root, model::ProfileTree& tree) {
  SourceManager sources;
  DiagnosticEngine quiet(sources);
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(
           root, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec) || !isProfilesFile(it->path())) continue;
    if (auto file = io::loadFile(it->path(), sources, quiet))
      io::readProfiles(*file, sources, quiet, tree);
  }
}

// Every profile the clones name: Configurations and parameter defaults.
std::set<std::string> profilesUsed(const std::vector<ClonedGroup>& clones) {
  std::set<std::string> used;
  auto addDefaults = [&](const std::vector<model::Parameter>& params) {
    for (const model::Parameter& p : params) {
      for (const model::DefaultValue& d : p.defaults) {
        if (d.profile) used.insert(*d.profile);
      }
    }
  };
  for (const ClonedGroup& c : clones) {
    for (const model::Configuration& conf : c.group.configurations)
      used.insert(conf.profileName);
    for (const model::StateEntry& e : c.group.states) {
      if (!e.state) continue;
      addDefaults(e.state->inputs);
      addDefaults(e.state->outputs);
      addDefaults(e.state->locals);
    }
  }
  used.erase(std::string(model::ProfileTree::kRoot));
  return used;
}

}  // namespace

std::optional<ProfilesUpdate> planProfiles(const resolve::Workspace& ws,
                                           const std::vector<ClonedGroup>& clones,
                                           const fs::path& intoPackage,
                                           const std::vector<fs::path>& shippedRoots,
                                           SourceManager& sources, DiagnosticEngine& diags) {
  model::ProfileTree known;
  for (const fs::path& root : shippedRoots)
    readProfilesUnder(root, known);
  readProfilesUnder(intoPackage, known);
  // Each missing profile with its parents, outermost first (Root left out).
  std::vector<std::vector<std::string>> missing;
  for (const std::string& name : profilesUsed(clones)) {
    if (known.find(name) != nullptr || ws.profiles().find(name) == nullptr)
      continue;  // defined where the clones go, or nowhere (validate reports that: SCC1307)
    std::vector<std::string> lineage = ws.profiles().lineage(name);
    std::reverse(lineage.begin(), lineage.end());
    lineage.erase(lineage.begin());
    missing.push_back(std::move(lineage));
  }
  if (missing.empty()) return std::nullopt;

  std::string package = packageNameOf(intoPackage);
  ProfilesUpdate update;
  update.file = intoPackage / "data" / package / ("StatechartProfiles-" + package + ".xml");
  std::set<std::string> sourcePackages;
  for (const ClonedGroup& c : clones)
    sourcePackages.insert(c.planned->group->package);

  if (!isWithin(intoPackage, update.file)) {
    diags.report(Rule::CloneOutsideInto, fileLoc(sources, update.file),
                 "the profiles file of the clones would be written outside '" +
                     intoPackage.string() + "'; nothing was written");
    return std::nullopt;
  }
  model::ProfileTree target;
  std::error_code ec;
  update.exists = fs::exists(fs::symlink_status(update.file, ec));
  if (update.exists) {
    std::string error;
    auto text = readFile(update.file, error);
    auto id = text ? std::optional(sources.addFile(update.file.string(), *text)) : std::nullopt;
    if (!id || !io::readProfiles(*id, sources, diags, target) ||
        io::writeProfiles(target) != *text) {
      Diagnostic& d = diags.report(
          Rule::CloneTargetExists, fileLoc(sources, update.file),
          "the clones name profiles this package's profiles file does not define, and scc clone "
          "rewrites only a file in scc's own layout, which this one is not; nothing was written");
      for (const auto& l : missing) {
        // From the first profile of the lineage the file lacks, as XML to paste.
        std::size_t first = 0;
        while (first + 1 < l.size() && target.find(l[first]) != nullptr)
          ++first;
        std::string xml;
        for (std::size_t i = first; i < l.size(); ++i)
          xml += "<Profile name=\"" + l[i] + "\"" + (i + 1 < l.size() ? ">" : "/>");
        for (std::size_t i = first; i + 1 < l.size(); ++i)
          xml += "</Profile>";
        d.note("add " + xml + " " +
               (first == 0 ? "in <Profiles>" : "in <Profile name=\"" + l[first - 1] + "\">"));
      }
      return std::nullopt;
    }
    update.oldContents = std::move(*text);
  }
  for (const auto& lineage : missing) {
    std::string parent(model::ProfileTree::kRoot);
    for (const std::string& name : lineage) {
      const model::Profile* conflict = nullptr;
      bool isNew = target.find(name) == nullptr;
      target.add(parent, name, {}, &conflict);
      if (conflict != nullptr) {
        diags
            .report(Rule::ProfileConflict, fileLoc(sources, update.file),
                    "profile '" + name + "' is defined here under '" +
                        (conflict->parent != nullptr ? conflict->parent->name : std::string("?")) +
                        "', but the clones' profile '" + name + "' is under '" + parent +
                        "'; nothing was written")
            .note("rename one of them, or move it under '" + parent + "'");
        return std::nullopt;
      }
      if (isNew) {
        update.added.push_back(name);
        // The package entries of the original, with the cloned groups' packages replaced by
        // the target package.
        std::set<std::string> packages;
        for (const std::string& p : ws.profiles().find(name)->packages)
          packages.insert(sourcePackages.contains(p) ? package : p);
        for (const std::string& p : packages)
          target.addPackage(name, p);
      }
      parent = name;
    }
  }
  update.contents = io::writeProfiles(target);
  return update;
}

std::string profilesPlanText(const ProfilesUpdate& update) {
  std::string out = "  profiles " + update.file.string() + ": " +
                    (update.exists ? "update" : "create") + ", adds ";
  for (std::size_t i = 0; i < update.added.size(); ++i)
    out += (i == 0 ? "" : ", ") + update.added[i];
  return out + "\n";
}

bool writeProfilesFile(const ProfilesUpdate& update, SourceManager& sources,
                       DiagnosticEngine& diags) {
  std::error_code ec;
  fs::create_directories(update.file.parent_path(), ec);
  std::string error;
  if (update.exists) {
    auto now = readFile(update.file, error);
    if (!now || *now != update.oldContents) {
      diags.report(Rule::CloneTargetExists, fileLoc(sources, update.file),
                   "file changed while scc clone ran; it was not overwritten");
      return false;
    }
  }
  // The new text goes to a temporary file beside it, then takes the file's place in one step: by
  // rename over the file read above, or, for a new file, by link(), which fails if a file
  // appeared since the plan (an existing file is never replaced).
  fs::path temp = update.file;
  temp += ".scc-clone.tmp";
  bool ok = writeFileIfChanged(temp, update.contents, error);
  int failure = 0;
  if (ok) {
    ok = update.exists ? std::rename(temp.c_str(), update.file.c_str()) == 0
                       : ::link(temp.c_str(), update.file.c_str()) == 0;
    failure = ok ? 0 : errno;
  }
  fs::remove(temp, ec);  // after link() the file keeps its own name; after rename it is gone
  if (!ok) {
    const bool appeared = failure == EEXIST && !update.exists;
    diags.report(
        appeared ? Rule::CloneTargetExists : Rule::CloneWriteFailed, fileLoc(sources, update.file),
        appeared
            ? std::string("file appeared while scc clone ran; it was not overwritten")
            : "cannot write: " + (error.empty() ? std::string(std::strerror(failure)) : error));
    return false;
  }
  return true;
}

}  // namespace scc::clone
