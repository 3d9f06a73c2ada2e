// Group-level rules: listed files, names, orphans, proxies and uuids (SCC100x, SCC1502/1508).
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "scc/check/CheckContext.h"
#include "scc/model/ProxyCatalog.h"
#include "scc/support/Files.h"
#include "scc/support/Text.h"

namespace scc::check {
namespace fs = std::filesystem;

namespace {

// The .xml files beside the group file that it does not list: the only sensible suggestions for
// a listed file that is missing (a listed file that exists is not what the author meant).
std::vector<std::string> unlistedXmlFilesIn(const model::Group& group) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(group.dir, ec)) {
    std::string filename = item.path().filename().string();
    bool listed = std::any_of(group.states.begin(), group.states.end(),
                              [&](const model::StateEntry& e) { return e.filename == filename; });
    if (item.path().extension() == ".xml" && !listed) out.push_back(filename);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// 8-4-4-4-12 upper-case hexadecimal digits, the whole string.
bool wellFormedUuid(std::string_view uuid) {
  constexpr std::string_view kShape = "XXXXXXXX-XXXX-XXXX-XXXX-XXXXXXXXXXXX";
  if (uuid.size() != kShape.size()) return false;
  for (std::size_t i = 0; i < kShape.size(); ++i) {
    char c = uuid[i];
    bool ok = kShape[i] == '-' ? c == '-' : (c >= '0' && c <= '9') || (c >= 'A' && c <= 'F');
    if (!ok) return false;
  }
  return true;
}

}  // namespace

void checkGroupFiles(CheckContext& ctx, const model::Group& group) {
  std::map<std::string, const model::StateEntry*> byFile;
  std::map<std::string, const model::StateEntry*> byStateName;
  std::vector<std::string> present;
  std::set<std::string> suggested;
  bool listedPresent = false;
  for (const model::StateEntry& e : group.states) {
    SourceLoc at = ctx.attr(e.loc, "filename");
    // Compared as the workspace reads them: "./A.xml" is "A.xml".
    std::string normal = fs::path(e.filename).lexically_normal().string();
    if (auto [it, inserted] = byFile.emplace(normal, &e); !inserted) {
      ctx.report(Rule::GroupStateListedTwice, at,
                 "group '" + group.name + "' lists '" + e.filename + "' twice")
          .note(ctx.attr(it->second->loc, "filename"), "first listed here");
      continue;
    }
    // Reported when the workspace refused to read it (SCC1009).
    if (!staysInside(e.filename)) continue;
    // Only a file that is not there is missing; one that cannot be read (a symlink loop) was
    // reported with the reason when it was read.
    // A file the workspace read is there (and is not looked up again).
    if (e.file == kNoFile && isMissing(group.dir / e.filename)) {
      if (!listedPresent) {
        present = unlistedXmlFilesIn(group);
        listedPresent = true;
      }
      std::string suggestion = closestMatch(e.filename, present);
      ctx.report(Rule::GroupFileMissing, at,
                 "group '" + group.name + "' lists state file '" + e.filename +
                     "', which does not exist" +
                     (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"))
          .note("looked for " + (group.dir / e.filename).string());
      // The file it names instead is no orphan: it is the one the listing meant.
      if (!suggestion.empty()) suggested.insert(suggestion);
      continue;
    }
    if (!e.state) continue;
    std::string expected = fs::path(e.filename).stem().string();
    if (e.state->name != expected) {
      ctx.report(Rule::GroupStateNameMismatch, ctx.attr(e.state->loc, "name"),
                 "state file '" + e.filename + "' holds state '" + e.state->name +
                     "'; the state's name must be the file name without '.xml' ('" + expected +
                     "')")
          .note(at, "listed by group '" + group.name + "' here");
      // Its name is wrong already: a clash with the state that really has that name would
      // only repeat the same mistake.
    } else if (auto [it, inserted] = byStateName.emplace(e.state->name, &e); !inserted) {
      ctx.report(Rule::GroupStateListedTwice, ctx.attr(e.state->loc, "name"),
                 "group '" + group.name + "' has two states named '" + e.state->name + "'")
          .note(ctx.attr(it->second->state->loc, "name"), "the other one is here");
    }
    if (e.state->version != "1.2") {
      ctx.report(Rule::StateVersion, ctx.attr(e.state->loc, "version"),
                 "state format version '" + e.state->version + "' is not 1.2; scc reads it as 1.2");
    }
  }
  for (const resolve::OrphanFile& o : ctx.ws.orphans()) {
    if (o.group != &group) continue;
    std::string filename = fs::path(ctx.sources.path(o.file)).filename().string();
    if (suggested.contains(filename)) continue;
    ctx.report(Rule::OrphanStateFile, SourceLoc{o.file, 0, 0, 0},
               "state file '" + filename + "' is not listed by group '" + group.name + "'")
        .note(group.loc,
              "add <State filename=\"" + filename + "\"/> to the group, or delete the file");
  }
}

void checkProxies(CheckContext& ctx, const model::Group& group) {
  std::vector<std::string> known;
  for (const model::ProxyInfo& p : model::knownProxies())
    known.emplace_back(p.member);
  for (const model::Proxy& p : group.proxies) {
    SourceLoc at = ctx.attr(p.loc, "value");
    auto member = model::proxyMember(p.value);
    if (!member) {
      ctx.report(Rule::ProxyKeyMalformed, at,
                 "proxy '" + p.value +
                     "' is not of the form <Lib>.<member>, e.g. "
                     "RobotAPIInterfaces.kinematicUnit");
      continue;
    }
    if (model::findProxy(p.value) == nullptr) {
      ctx.report(Rule::ProxyKeyUnknown, at,
                 "proxy '" + p.value + "' names a component scc does not know" +
                     didYouMean(std::string(*member), known))
          .note("scc knows: " + join(known, ", "));
    }
  }
}

void checkUuids(CheckContext& ctx, const std::vector<const model::Group*>& groups) {
  std::set<const model::State*> reported;
  for (const model::Group* g : groups) {
    for (const model::StateEntry& e : g->states) {
      if (!e.state) continue;
      const model::State& s = *e.state;
      // Looked up only for a diagnostic: it needs the file's line table.
      auto at = [&] { return ctx.attr(s.loc, "uuid"); };
      if (!wellFormedUuid(s.uuid)) {
        ctx.report(Rule::UuidMalformed, at(),
                   "uuid '" + s.uuid + "' of state '" + s.name +
                       "' is not 8-4-4-4-12 upper-case hexadecimal (like "
                       "5CC0A17E-0000-4000-8000-000000000001)");
        continue;
      }
      for (const resolve::StateRef& other : ctx.ws.statesWithUuid(s.uuid)) {
        const model::State* o = other.state();
        if (o == &s || o == nullptr || reported.contains(o)) continue;
        ctx.report(Rule::UuidDuplicate, at(),
                   "state '" + s.name + "' of group '" + g->name +
                       "' has the same uuid as state '" + o->name + "' of group '" +
                       other.group->name + "'; every state needs its own uuid")
            .note(ctx.attr(o->loc, "uuid"), "the other state is here");
        reported.insert(&s);
      }
    }
  }
}

}  // namespace scc::check
