#include "scc/model/ProfileTree.h"

#include <functional>

namespace scc::model {

ProfileTree::ProfileTree() {
  profiles_.push_back(Profile{std::string(kRoot), nullptr, {}, {}, {}});
}

Profile* ProfileTree::findMutable(std::string_view name) {
  for (Profile& p : profiles_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const Profile* ProfileTree::find(std::string_view name) const {
  for (const Profile& p : profiles_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const Profile* ProfileTree::add(std::string_view parent, std::string_view name, SourceLoc loc,
                                const Profile** conflict) {
  if (conflict != nullptr) *conflict = nullptr;
  Profile* parentProfile = findMutable(parent);
  if (parentProfile == nullptr) parentProfile = &profiles_.front();
  if (Profile* existing = findMutable(name)) {
    if (existing->parent != parentProfile && existing != &profiles_.front()) {
      if (conflict != nullptr) *conflict = existing;
    }
    return existing;
  }
  Profile& p = profiles_.emplace_back();
  p.name = std::string(name);
  p.parent = parentProfile;
  p.loc = loc;
  parentProfile->children.push_back(&p);
  return &p;
}

void ProfileTree::addPackage(std::string_view profile, std::string package) {
  if (Profile* p = findMutable(profile)) p->packages.push_back(std::move(package));
}

std::vector<std::string> ProfileTree::lineage(std::string_view name) const {
  std::vector<std::string> out;
  for (const Profile* p = find(name); p != nullptr; p = p->parent)
    out.push_back(p->name);
  return out;
}

std::vector<std::string> ProfileTree::names() const {
  std::vector<std::string> out;
  std::function<void(const Profile&)> walk = [&](const Profile& p) {
    out.push_back(p.name);
    for (const Profile* c : p.children)
      walk(*c);
  };
  walk(root());
  return out;
}

}  // namespace scc::model
