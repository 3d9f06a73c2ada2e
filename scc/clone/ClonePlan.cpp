#include "scc/clone/ClonePlan.h"

#include <algorithm>
#include <deque>
#include <map>

#include "scc/resolve/Resolver.h"
#include "scc/support/Files.h"

namespace scc::clone {

const PlannedGroup* ClonePlan::find(std::string_view originalName) const {
  for (const PlannedGroup& g : groups) {
    if (g.name == originalName) return &g;
  }
  return nullptr;
}

std::optional<std::string> ClonePlan::renamed(std::string_view originalName) const {
  const PlannedGroup* g = find(originalName);
  if (g == nullptr || g->action == Action::Leave) return std::nullopt;
  return g->newName;
}

std::size_t ClonePlan::count(Action action) const {
  return static_cast<std::size_t>(
      std::count_if(groups.begin(), groups.end(),
                    [action](const PlannedGroup& g) { return g.action == action; }));
}

bool isValidPrefix(std::string_view prefix) {
  if (prefix.empty()) return false;
  auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!alpha(prefix.front())) return false;
  return std::all_of(prefix.begin(), prefix.end(),
                     [&](char c) { return alpha(c) || (c >= '0' && c <= '9'); });
}

ClonePlan planClone(const resolve::Workspace& ws, const std::vector<const model::Group*>& roots,
                    const PlanOptions& options) {
  ClonePlan plan;
  plan.prefix = options.prefix;
  std::map<std::string, std::size_t, std::less<>> index;
  std::deque<std::size_t> queue;

  auto isShipped = [&](const model::Group& g) {
    return std::any_of(options.shippedRoots.begin(), options.shippedRoots.end(),
                       [&](const std::filesystem::path& root) { return isWithin(root, g.file); });
  };
  auto visit = [&](const std::string& name, const model::Group* group, const std::string& from) {
    if (auto it = index.find(name); it != index.end()) {
      auto& usedBy = plan.groups[it->second].usedBy;
      if (!from.empty() && std::find(usedBy.begin(), usedBy.end(), from) == usedBy.end())
        usedBy.push_back(from);
      return;
    }
    PlannedGroup p;
    p.name = name;
    p.group = group;
    if (!from.empty()) p.usedBy.push_back(from);
    const model::Group* existing = ws.findGroup(options.prefix + name);
    if (std::find(options.keep.begin(), options.keep.end(), name) != options.keep.end()) {
      p.reason = "--keep";
    } else if (group == nullptr) {
      p.reason = "not on the package path";
    } else if (isShipped(*group)) {
      p.reason = "ships with scc";
    } else if (existing != nullptr) {
      p.action = Action::Reuse;
      p.newName = existing->name;
      p.existing = existing;
    } else {
      p.action = Action::Clone;
      p.newName = options.prefix + name;
    }
    index.emplace(name, plan.groups.size());
    if (p.action == Action::Clone) queue.push_back(plan.groups.size());
    plan.groups.push_back(std::move(p));
  };

  for (const model::Group* root : roots)
    visit(root->name, root, "");
  // Only cloned groups are followed: a reused clone already points where it should, and the
  // references of a group that is left stay as they are.
  while (!queue.empty()) {
    const std::size_t at = queue.front();
    queue.pop_front();
    const model::Group* g = plan.groups[at].group;
    for (const std::string& name : resolve::referencedGroupNames(*g)) {
      if (name == g->name) continue;
      visit(name, ws.findGroup(name), g->name);
    }
  }
  return plan;
}

}  // namespace scc::clone
