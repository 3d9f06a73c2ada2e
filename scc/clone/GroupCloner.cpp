#include "scc/clone/GroupCloner.h"

#include <algorithm>
#include <set>

#include "scc/clone/ConfigurationKeys.h"
#include "scc/io/XmlWriter.h"
#include "scc/support/Text.h"

namespace scc::clone {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kOffererSuffix = "RemoteStateOfferer";

// (group, old uuid) -> new uuid for every state of every cloned group.
using UuidMap = std::map<std::pair<std::string, std::string>, std::string>;

// What scc generate writes; a copy of an old one in the group folder would only be stale.
bool isGeneratedFile(const fs::path& p) {
  std::string name = p.filename().string();
  return name.find(".generated.") != std::string::npos;
}

fs::path cloneDir(const model::Group& original, const std::string& newName,
                  const CloneDestination& dest, fs::path& root, std::string& package) {
  if (dest.intoPackage) {
    package = packageNameOf(*dest.intoPackage);
    root = *dest.intoPackage;
    return *dest.intoPackage / "source" / package / "statecharts" / newName;
  }
  package = original.package;
  root = original.dir.parent_path();
  return root / newName;
}

class Cloner {
 public:
  Cloner(const resolve::Workspace& ws, const ClonePlan& plan, DiagnosticEngine& diags)
      : plan_(plan), diags_(diags), sources_(ws.sources()) {}

  void assignUuids(UuidSource& uuids) {
    for (const PlannedGroup& p : plan_.groups) {
      if (p.action != Action::Clone) continue;
      for (const model::StateEntry& e : p.group->states) {
        if (e.state) uuids_[{p.name, e.state->uuid}] = uuids.next();
      }
    }
  }

  ClonedGroup clone(const PlannedGroup& p, const CloneDestination& dest) {
    ClonedGroup out;
    out.planned = &p;
    const model::Group& original = *p.group;
    std::string package;
    out.dir = cloneDir(original, p.newName, dest, out.root, package);
    out.group = original;
    out.group.name = p.newName;
    out.group.package = package;
    out.group.file = out.dir / (p.newName + ".scgxml");
    out.group.dir = out.dir;
    for (model::Configuration& c : out.group.configurations)
      c.text = renameKeys(original, c);
    std::set<fs::path> listed;
    for (model::StateEntry& e : out.group.states) {
      listed.insert(fs::weakly_canonical(original.dir / e.filename));
      if (!e.state) continue;
      auto copy = std::make_shared<model::State>(*e.state);
      rewriteState(original, *copy);
      e.state = copy;
      out.files.push_back(
          {FileKind::Xml, out.dir / e.filename, original.dir / e.filename, io::writeState(*copy)});
    }
    out.files.push_back({FileKind::Xml, out.group.file, original.file, io::writeGroup(out.group)});
    listed.insert(fs::weakly_canonical(original.file));
    addOtherFiles(original, p.newName, out, listed);
    return out;
  }

 private:
  std::string renameKeys(const model::Group& original, const model::Configuration& c) {
    SourceLoc content = sources_.contentLoc(c.loc);
    return renameOfferersInKeys(c.text, [&](std::string_view group) -> std::optional<std::string> {
      if (auto renamed = plan_.renamed(group)) return renamed;
      if (group != original.name) {
        SourceLoc at = content.valid() ? sources_.locationOf(content.file, content.offset) : c.loc;
        for (const PropertyKey& k : propertyKeys(c.text)) {
          if (offererGroupOfKey(k.key) == std::string(group) && content.valid()) {
            at = sources_.locationOf(content.file, content.offset + k.offset);
            break;
          }
        }
        diags_
            .report(Rule::CloneStaleKey, at,
                    "Configuration key of group '" + original.name +
                        "' names the offerer of group '" + std::string(group) +
                        "', which is not cloned; the key is copied unchanged")
            .note("the group's own keys begin with 'ArmarX." + original.name +
                  std::string(kOffererSuffix) + ".'");
      }
      return std::nullopt;
    });
  }

  void rewriteState(const model::Group& original, model::State& s) {
    s.uuid = uuids_.at({original.name, s.uuid});
    for (model::Substate& sub : s.substates) {
      switch (sub.kind) {
        case model::SubstateKind::Local:
          if (auto it = uuids_.find({original.name, sub.refuuid}); it != uuids_.end())
            sub.refuuid = it->second;
          break;
        case model::SubstateKind::Remote:
          rewriteRemote(sub);
          break;
        case model::SubstateKind::DynamicRemote:
          diags_.report(Rule::CloneDynamicRemote, sub.loc,
                        "DynamicRemoteState '" + sub.name + "' of state '" + s.name +
                            "' chooses its target at run time; scc clone leaves the proxyName and "
                            "stateName it "
                            "is given as they are");
          break;
        case model::SubstateKind::End:
          break;
      }
    }
  }

  void rewriteRemote(model::Substate& sub) {
    auto groupName = model::groupNameFromOfferer(sub.proxyName);
    if (!groupName) return;
    const PlannedGroup* target = plan_.find(*groupName);
    if (target == nullptr || target->action == Action::Leave) return;
    if (target->action == Action::Clone) {
      if (auto it = uuids_.find({target->name, sub.refuuid}); it != uuids_.end())
        sub.refuuid = it->second;
      sub.proxyName = target->newName + std::string(kOffererSuffix);
      return;
    }
    // Reused: the state of the existing clone that has the referenced state's name.
    const model::StateEntry* ref = target->group->findStateByUuid(sub.refuuid);
    const model::StateEntry* there =
        ref != nullptr ? target->existing->findStateByName(ref->state->name) : nullptr;
    if (there == nullptr || there->visibility() != model::Visibility::Public) {
      std::string stateName = ref != nullptr ? ref->state->name : sub.refuuid;
      diags_
          .report(Rule::CloneReusedStateMissing, sources_.attributeLoc(sub.loc, "refuuid"),
                  "RemoteState '" + sub.name + "' uses state '" + stateName + "' of group '" +
                      target->name + "', but the existing clone '" + target->newName + "' has " +
                      (there == nullptr ? "no state of that name" : "it only as a private state"))
          .note(target->existing->loc,
                "the existing clone is here; add the state, make it public, or --keep '" +
                    target->name + "'");
      return;
    }
    sub.refuuid = there->state->uuid;
    sub.proxyName = target->existing->offererName();
  }

  void addOtherFiles(const model::Group& original, const std::string& newName, ClonedGroup& out,
                     const std::set<fs::path>& listed) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(
             original.dir, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) break;
      if (it->is_regular_file(ec)) files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      if (listed.contains(fs::weakly_canonical(f, ec)) || isGeneratedFile(f)) continue;
      fs::path rel = f.lexically_relative(original.dir);
      fs::path dest =
          out.dir / rel.parent_path() / clonedFileName(original, newName, rel.filename().string());
      out.files.push_back({isCppFile(f) ? FileKind::Code : FileKind::Copy, dest, f, {}});
    }
  }

  const ClonePlan& plan_;
  DiagnosticEngine& diags_;
  const SourceManager& sources_;
  UuidMap uuids_;
};

}  // namespace

bool isCppFile(const fs::path& path) {
  static const std::set<std::string> kExtensions = {".h",  ".hh",  ".hpp", ".hxx", ".cpp",
                                                    ".cc", ".cxx", ".ipp", ".inl"};
  return kExtensions.contains(path.extension().string());
}

std::string packageNameOf(const fs::path& packageDir) {
  std::error_code ec;
  fs::path dir = fs::weakly_canonical(fs::absolute(packageDir, ec), ec);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "source", ec)) {
    if (e.is_directory(ec)) names.push_back(e.path().filename().string());
  }
  if (names.size() == 1) return names.front();
  return dir.filename().string();
}

std::string clonedFileName(const model::Group& original, const std::string& newName,
                           const std::string& fileName) {
  std::string stem = fileName.substr(0, fileName.find('.'));
  if (!startsWith(stem, original.name)) return fileName;
  if (original.findStateByName(stem) != nullptr) return fileName;
  return newName + fileName.substr(original.name.size());
}

std::vector<ClonedGroup> cloneGroups(const resolve::Workspace& ws, const ClonePlan& plan,
                                     const CloneDestination& destination, UuidSource& uuids,
                                     DiagnosticEngine& diags) {
  Cloner cloner(ws, plan, diags);
  cloner.assignUuids(uuids);
  std::vector<ClonedGroup> out;
  for (const PlannedGroup& p : plan.groups) {
    if (p.action == Action::Clone) out.push_back(cloner.clone(p, destination));
  }
  return out;
}

}  // namespace scc::clone
